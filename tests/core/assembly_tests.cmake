# Tests of the assembly model and its JSON formats.
