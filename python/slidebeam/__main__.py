"""The `slidebeam` console command: the same C++ CLI as the native executable."""
import sys

from . import _core


def main(argv=None) -> int:
    args = ["slidebeam"] + (sys.argv[1:] if argv is None else list(argv))
    return _core.cli_main(args)


if __name__ == "__main__":
    sys.exit(main())
