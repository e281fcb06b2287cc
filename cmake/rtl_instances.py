"""The hls instances of a config whose type has an RTL datapath, one per line:
`instance type port:in|out,...` (models/rtl/CMakeLists.txt Verilates each)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from gen import catalog  # noqa: E402
from gen.config import load_config  # noqa: E402


def main(path: str) -> None:
    cat = catalog.load()
    for comp in load_config(path, catalog=cat)["components"]:
        block = cat.get(comp["type"])
        if comp["kind"] == "hls" and block.rtl_datapath:
            ports = ",".join(f"{s.name}:{s.direction}" for s in block.streams)
            print(comp["name"], block.type, ports)


if __name__ == "__main__":
    main(sys.argv[1])
