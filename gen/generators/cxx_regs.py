"""C++ register definitions for the SystemC models (contract §3)."""
from __future__ import annotations

import os
from typing import Any, Dict, Optional

from .base import Generator, OutputDir


class _HlsControl:
    description = "Vitis HLS ap_ctrl_hs control and WIDTH/HEIGHT: the registers every hls block shares."


HLS_CONTROL = _HlsControl()


class CxxRegs(Generator):
    """cxx/stereovp/regs/<namespace>.h for every catalog window with registers,
    and stereovp/regs/index.h listing them all by type and window name."""

    def headers(self):
        """(relative path, block, window) of every header, independent of any config."""
        for block in self.catalog:
            for window in block.register_windows():
                ns = block.namespace(window)
                yield f"stereovp/regs/{ns}.h", block, window

    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        for rel, block, window in self.headers():
            text = self.render("cxx_regs.h.j2", block=block, window=window,
                               namespace=block.namespace(window),
                               source=os.path.relpath(block.file))
            out.write(rel, text)
        window = self.catalog.hls_control_window()
        if window:
            out.write("stereovp/regs/hls_control.h", self.render(
                "cxx_regs.h.j2", block=HLS_CONTROL, window=window, namespace="hls_control",
                source="gen/schema/hls.yaml"))
        out.write("stereovp/regs/index.h", self.render("cxx_regs_index.h.j2", headers=list(self.headers())))
