# Runs an example that writes a PNG (its first argument) into a temporary folder and checks that
# the figure is there and draws something: a PNG of at least the given size with content in
# the middle of the image. Usage: check_example.py EXAMPLE.py MIN_WIDTH MIN_HEIGHT
import os
import subprocess
import sys
import tempfile

import matplotlib.image


def main():
    example, min_width, min_height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    with tempfile.TemporaryDirectory() as folder:
        png = os.path.join(folder, "figure.png")
        subprocess.run([sys.executable, example, png], check=True)
        with open(png, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", "not a PNG"
        pixels = matplotlib.image.imread(png)
        height, width = pixels.shape[:2]
        assert width >= min_width and height >= min_height, (width, height)
        # The middle of the figure is inside the axes, away from labels, ticks and title: what is
        # dark there is the plot's content.
        middle = pixels[height // 5:4 * height // 5, width // 5:4 * width // 5, :3]
        dark = (middle.mean(axis=2) < 0.5).mean()
        assert 0.001 < dark < 0.5, f"{dark:.2%} of the pixels in the middle are dark"
        print(f"{example}: {width} x {height}, {dark:.2%} of the middle dark")


if __name__ == "__main__":
    main()
