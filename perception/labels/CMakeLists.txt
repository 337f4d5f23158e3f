# Label images, grasp rectangles, augmentation (core library).
