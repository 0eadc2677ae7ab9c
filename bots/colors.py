"""Java's ``java.awt.Color`` constants as RGB tuples, for ``set_colors``."""

BLACK = (0, 0, 0)
BLUE = (0, 0, 255)
CYAN = (0, 255, 255)
DARK_GRAY = (64, 64, 64)
GRAY = (128, 128, 128)
GREEN = (0, 255, 0)
LIGHT_GRAY = (192, 192, 192)
MAGENTA = (255, 0, 255)
ORANGE = (255, 200, 0)
PINK = (255, 175, 175)
RED = (255, 0, 0)
WHITE = (255, 255, 255)
YELLOW = (255, 255, 0)
ROBOCODE_DEFAULT_BODY = (41, 41, 140)
"""Robocode's colour for a body, gun or radar that a bot does not colour itself (0x29298C)."""
ROBOCODE_DEFAULT_SCAN = BLUE
"""Robocode's default radar-arc colour."""
ROBOCODE_DEFAULT_BULLET = WHITE
"""Robocode's default bullet colour."""
