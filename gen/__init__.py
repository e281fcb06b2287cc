"""stereovp generator: SoC config validation, block catalog and code generation.

Everything here is pure functions over immutable inputs; there is no global
mutable state, so the VP (through ``python3 -m gen.config``) and the generator
see exactly the same rules.
"""
