# Bullet plant: library tracepick_bullet (alias tracepick::bullet).
