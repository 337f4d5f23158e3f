# Tests of the fcn layer (ctest prefix fcn.).
