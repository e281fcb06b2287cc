"""Output generators. Each is a Generator subclass; ALL lists them in run order."""
from .base import Generator, OutputDir, make_env
from .catalog_hash import CatalogHashHeader
from .cocotb_benches import CocotbBenches
from .cxx_model import CxxModel
from .cxx_regs import CxxRegs
from .docs import Docs
from .fusesoc import FuseSoc
from .ipxact import IpXact
from .vivado import Vivado
from .rtl import Rtl
from .soc_header import LinkerMemory, SocHeader
from .xparameters import XParameters

CONFIG_GENERATORS = (SocHeader, LinkerMemory, XParameters, Rtl, Docs, FuseSoc, CocotbBenches, IpXact, Vivado)

__all__ = ["Generator", "OutputDir", "make_env", "CxxModel", "CxxRegs", "CatalogHashHeader", "SocHeader", "LinkerMemory",
           "XParameters", "Rtl", "Docs", "FuseSoc", "CocotbBenches", "IpXact", "Vivado",
           "CONFIG_GENERATORS"]
