# The FCN in libtorch: library tracepick_fcn (alias tracepick::fcn).
