"""xparameters.h: the config in the names Xilinx's standalone BSP and drivers
(embeddedsw: XScuGic, XAxiDma, XUartPs, the ZynqMP start-up) read, so the
vendor's own driver code builds for this SoC unmodified (docs/FIRMWARE.md §5).
The values are the config's, the same as soc.h's."""
from __future__ import annotations

from typing import Any, Dict, List, Optional

from .base import Generator, OutputDir


def _of_type(config: Dict[str, Any], *types: str) -> List[Dict[str, Any]]:
    return [c for c in config["components"] if c["type"] in types]


def _window(comp: Dict[str, Any], key: str = "base") -> Dict[str, int]:
    region = next(r for r in comp["regions"] if r["base_key"] == key)
    return {"base": region["base"], "high": region["base"] + region["size"] - 1}


class XParameters(Generator):
    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        assert config is not None
        gics = [{"comp": c, "dist": _window(c), "cpu": _window(c, "cpu_interface")} for c in _of_type(config, "gic400")]
        uarts = [{"comp": c, **_window(c)} for c in _of_type(config, "cadence_uart")]
        dmas = [{"comp": c, **_window(c)} for c in _of_type(config, "axi_dma")]
        ddrs = [{"comp": c, **_window(c)} for c in _of_type(config, "ddr4")]
        out.write("include/xparameters.h", self.render("xparameters.h.j2", config=config, gics=gics, uarts=uarts,
                                                       dmas=dmas, ddrs=ddrs))
