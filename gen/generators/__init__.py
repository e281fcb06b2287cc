"""Output generators. Each is a Generator subclass; ALL lists them in run order."""
from .base import Generator, OutputDir, make_env
from .cxx_regs import CxxRegs
from .soc_header import LinkerMemory, SocHeader

CONFIG_GENERATORS = (SocHeader, LinkerMemory)

__all__ = ["Generator", "OutputDir", "make_env", "CxxRegs", "SocHeader", "LinkerMemory",
           "CONFIG_GENERATORS"]
