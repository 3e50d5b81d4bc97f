"""Temporary names for the files the report writes and then renames onto their final names."""
import os


def temp_name(path):
    """PATH.tmp.<pid>, as the C++ writers name theirs (io/atomic_file.hpp).

    Two reports of one run directory (a killed calibrate's report child, which can outlive it,
    beside its restart's) then never share a temporary file, and a restart of calibrate removes
    the ones a dead writer left.
    """
    return f"{path}.tmp.{os.getpid()}"
