# SPDX-License-Identifier: MIT
"""Where the benches find the data that is not bundled (the Radish logs, the MovingAI maps): the
folder named by the AUTONAV_DATA environment variable, holding carmen/ and movingai/ (bench/README.md)."""
import os, sys


def data_dir(sub):
    """AUTONAV_DATA/sub, or a clear exit when AUTONAV_DATA is not set."""
    base = os.environ.get("AUTONAV_DATA")
    if not base:
        sys.exit(f"{os.path.basename(sys.argv[0])}: set AUTONAV_DATA to the folder that holds "
                 f"{sub}/ (or pass its path as an option; bench/README.md)")
    return os.path.join(base, sub)
