# Tests of the parts layer (ctest prefix parts.).
