"""Parses .core files with FuseSoC's own CAPI2 parser; prints per core and target the
tool (legacy tool API) or flow and flow options (flow API), toplevel, files (name,
type, where `copyto` puts it in the work root) and parameter defaults FuseSoC
resolves, as JSON.

Run with an interpreter that imports fusesoc (run.sh installs it into build/pydeps;
tests/gen/test_handoff.py sets PYTHONPATH), not in the test process: FuseSoC's
pinned dependencies must not shadow Debian's yaml/jinja2 there.
"""
import json
import sys

from fusesoc.capi2.coreparser import Core2Parser
from fusesoc.core import Core


def describe(path):
    core = Core(Core2Parser(), path)
    targets = {}
    for name in core.get_data({}).targets:
        flags = core.get_flags(name)
        flags.update(target=name, is_toplevel=True)
        targets[name] = {"tool": flags.get("tool"), "flow": core.get_flow(flags),
                         "flow_options": core.get_flow_options(flags), "toplevel": core.get_toplevel(flags),
                         "files": [(f["name"], f.get("file_type"), f.get("copyto"))
                                   for f in core.get_files(flags)],
                         "parameters": {k: v.get("default") for k, v in core.get_parameters(flags).items()},
                         "tool_options": core.get_tool_options(flags) if "tool" in flags else {}}
    return str(core.name), targets


if __name__ == "__main__":
    print(json.dumps(dict(describe(p) for p in sys.argv[1:]), indent=1, default=str))
