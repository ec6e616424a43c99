# Tests of the queries.
