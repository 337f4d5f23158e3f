# Tests of the rendering layer (ctest prefix rendering.).
