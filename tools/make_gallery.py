#!/usr/bin/env python3
"""Regenerates docs/gallery/*.png (docs/gallery.md) with the installed slidebeam:
`python tools/make_gallery.py [--only NAME ...] [--dpi 90]`."""
import os
import sys

from slidebeam.gallery import main

if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    sys.exit(main([os.path.normpath(os.path.join(here, "..", "docs", "gallery"))] + sys.argv[1:]))
