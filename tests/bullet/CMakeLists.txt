# Tests of the bullet layer (ctest prefix bullet.).
