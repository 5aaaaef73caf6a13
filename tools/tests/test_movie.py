"""seaice movie and seaice snapshot: framing, frame picks, and a real ffmpeg movie."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from seaice import __main__ as cli  # noqa: E402
from seaice import movie, snapshot  # noqa: E402


def write_dump(path, nframes=4, n=20):
    """Disks drifting to +x and sinking, one column 'c' from 0 to n-1."""
    with open(path, "w") as f:
        for k in range(nframes):
            f.write(f"ITEM: TIMESTEP\n{100 * k}\nITEM: NUMBER OF ATOMS\n{n}\n"
                    "ITEM: BOX BOUNDS pp pp pp\n0 50\n-5 5\n-0.5 0.5\n"
                    "ITEM: ATOMS id x y radius c\n")
            for i in range(n):
                f.write(f"{i + 1} {i * 0.5 + 2.0 * k} {-0.1 * k} 0.25 {i}\n")


class TestMovie(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.dump = os.path.join(self.tmp, "snap.dump")
        write_dump(self.dump)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_framing_holds_every_floe_of_every_frame(self):
        frames = snapshot.read_dump(self.dump)
        (x0, x1), (y0, y1) = movie.framing(frames, margin=0.05, sea_level=0.0)
        # floes from x = -0.25 (first frame) to 9.5 + 6 + 0.25; y from -0.55 to 0.25
        self.assertAlmostEqual(x0, -0.25 - 0.05 * 16.0)
        self.assertAlmostEqual(x1, 15.75 + 0.05 * 16.0)
        self.assertLess(y0, -0.55)
        self.assertGreater(y1, 0.25)
        self.assertEqual(movie.pick(frames, [0, 0.5, -1]), [0, 2, 3])
        with self.assertRaisesRegex(ValueError, "frame 9: the dump has 4 frames"):
            movie.pick(frames, [9])

    def test_snapshot_and_errors(self):
        out = os.path.join(self.tmp, "s.png")
        self.assertEqual(cli.main(["snapshot", self.dump, "-o", out, "--frames", "0,-1",
                                   "--color", "c", "--exaggeration", "4"]), 0)
        with open(out, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertEqual(cli.main(["snapshot", self.dump, "-o", out, "--color", "nope"]), 1)
        self.assertEqual(cli.main(["movie", self.dump, "-o", out]), 1)  # not .mp4 or .gif

    @unittest.skipUnless(shutil.which("ffmpeg") and shutil.which("ffprobe"),
                         "ffmpeg not installed (tools/setup.sh --debs)")
    def test_movie_has_every_frame(self):
        for view in ("side", "plan"):
            out = os.path.join(self.tmp, f"{view}.mp4")
            self.assertEqual(cli.main(["movie", self.dump, "-o", out, "--view", view,
                                       "--color", "c", "--fps", "5", "--width", "640"]), 0)
            probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_entries",
                                    "stream=nb_read_frames,width,codec_name", "-of",
                                    "default=nw=1", out], capture_output=True, text=True)
            self.assertIn("codec_name=h264", probe.stdout)
            self.assertIn("nb_read_frames=4", probe.stdout)
            self.assertIn("width=640", probe.stdout)


if __name__ == "__main__":
    unittest.main()
