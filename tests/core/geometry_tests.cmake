# Tests of the geometry and the pairwise configuration spaces.
