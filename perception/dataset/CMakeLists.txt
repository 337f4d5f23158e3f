# LabelMe / dataset I/O and preprocessing (core library).
