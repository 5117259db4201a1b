"""The ``ridefmu`` command of the Python package: the same command line as the binary."""

import sys

from . import _native


def main() -> None:
    sys.stdout.flush()
    sys.exit(_native.main(["ridefmu", *sys.argv[1:]]))


if __name__ == "__main__":
    main()
