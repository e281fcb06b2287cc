"""A tiny safe expression language for catalog formulas and checks.

Catalog entries write things like ``window * window - 1 <= 64`` or
``ceil(max_width / 1024)``; we evaluate them over the parameter values with a
whitelist of AST nodes so that a catalog file can never run arbitrary code.
"""
from __future__ import annotations

import ast
import functools
import math
import operator
from typing import Any, Callable, Dict, Mapping

_BINOPS: Dict[type, Callable[[Any, Any], Any]] = {
    ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
    ast.Div: operator.truediv, ast.FloorDiv: operator.floordiv, ast.Mod: operator.mod,
    ast.Pow: operator.pow, ast.LShift: operator.lshift, ast.RShift: operator.rshift,
    ast.BitAnd: operator.and_, ast.BitOr: operator.or_,
}
_CMPOPS: Dict[type, Callable[[Any, Any], bool]] = {
    ast.Eq: operator.eq, ast.NotEq: operator.ne, ast.Lt: operator.lt,
    ast.LtE: operator.le, ast.Gt: operator.gt, ast.GtE: operator.ge,
}


def clog2(x: int) -> int:
    """Bits needed to index x entries (Verilog $clog2)."""
    return max(0, (int(x) - 1).bit_length())


FUNCTIONS: Dict[str, Callable[..., Any]] = {
    "ceil": lambda x: int(math.ceil(x)), "floor": lambda x: int(math.floor(x)),
    "min": min, "max": max, "clog2": clog2, "abs": abs,
    "bits": lambda x: max(1, int(x).bit_length()),  # bits to hold the value x
    # RAMB18 primitives of one memory of depth words of width bits (gen/resources.py),
    # for formulas that place a memory by its size (BRAM or DDR).
    "bram18k": lambda depth, width: _bram18k(int(depth), int(width)),
}


def _bram18k(depth: int, width: int) -> int:
    from .resources import bram18k   # resources imports this module
    return bram18k(1, depth, width)


class ExprError(ValueError):
    pass


def compile_expr(text: str) -> ast.Expression:
    """The expression's tree, shared by every caller (none of them changes it)."""
    return _parse(str(text))


# The catalog's formulas are evaluated once per point of a sweep: parsed once.
@functools.lru_cache(maxsize=4096)
def _parse(text: str) -> ast.Expression:
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        raise ExprError(f"bad expression '{text}': {exc.msg}") from None
    return tree


def names_in(text: str) -> set:
    tree = compile_expr(text)
    return {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)} - set(FUNCTIONS)


def evaluate(text: Any, env: Mapping[str, Any]) -> Any:
    """Evaluate an expression (or return a literal number unchanged)."""
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        return text
    return _eval(compile_expr(text).body, env, str(text))


def _eval(node: ast.AST, env: Mapping[str, Any], src: str) -> Any:
    # Strings only for comparing an enum parameter ("state_memory == 'ddr'").
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float, bool, str)):
        return node.value
    if isinstance(node, ast.Name):
        if node.id in ("true", "false"):
            return node.id == "true"
        if node.id not in env:
            raise ExprError(f"unknown name '{node.id}' in '{src}'")
        return env[node.id]
    if isinstance(node, ast.BinOp) and type(node.op) in _BINOPS:
        return _BINOPS[type(node.op)](_eval(node.left, env, src), _eval(node.right, env, src))
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.Not)):
        val = _eval(node.operand, env, src)
        return -val if isinstance(node.op, ast.USub) else not val
    if isinstance(node, ast.BoolOp):
        vals = [_eval(v, env, src) for v in node.values]
        return all(vals) if isinstance(node.op, ast.And) else any(vals)
    if isinstance(node, ast.Compare):
        left = _eval(node.left, env, src)
        for op, comp in zip(node.ops, node.comparators):
            right = _eval(comp, env, src)
            if type(op) not in _CMPOPS or not _CMPOPS[type(op)](left, right):
                return False
            left = right
        return True
    if isinstance(node, ast.IfExp):
        branch = node.body if _eval(node.test, env, src) else node.orelse
        return _eval(branch, env, src)
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in FUNCTIONS:
        return FUNCTIONS[node.func.id](*[_eval(a, env, src) for a in node.args])
    raise ExprError(f"unsupported construct in expression '{src}'")


_VERILOG_BINOPS = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.FloorDiv: "/",
                   ast.Mod: "%", ast.Pow: "**", ast.LShift: "<<", ast.RShift: ">>",
                   ast.BitAnd: "&", ast.BitOr: "|"}


def to_verilog(text: Any, rename: Callable[[str], str] = str.upper) -> str:
    """A catalog integer expression as a Verilog constant expression over parameters.

    Only integer arithmetic is translated ('/' and '//' both become Verilog's
    integer division); clog2 becomes $clog2.
    """
    if isinstance(text, int) and not isinstance(text, bool):
        return str(text)
    return _verilog(compile_expr(text).body, rename, str(text))


def _verilog(node: ast.AST, rename: Callable[[str], str], src: str) -> str:
    if isinstance(node, ast.Constant) and isinstance(node.value, int) and not isinstance(node.value, bool):
        return str(node.value)
    if isinstance(node, ast.Name):
        return rename(node.id)
    if isinstance(node, ast.BinOp) and type(node.op) in _VERILOG_BINOPS:
        return f"({_verilog(node.left, rename, src)} {_VERILOG_BINOPS[type(node.op)]} " \
               f"{_verilog(node.right, rename, src)})"
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        return f"(-{_verilog(node.operand, rename, src)})"
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "clog2":
        return f"$clog2({_verilog(node.args[0], rename, src)})"
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("max", "min"):
        a, b = (_verilog(x, rename, src) for x in node.args)
        op = ">" if node.func.id == "max" else "<"
        return f"(({a}) {op} ({b}) ? ({a}) : ({b}))"
    raise ExprError(f"expression '{src}' cannot be expressed in Verilog")


_CXX_BINOPS = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.LShift: "<<", ast.RShift: ">>",
               ast.BitAnd: "&", ast.BitOr: "|"}
# Operators whose Python meaning C++ lacks (true division, floor division and
# modulo, power) map onto helpers of models/common/catalog_model.h.
_CXX_HELPER_BINOPS = {ast.Div: "truediv", ast.FloorDiv: "floordiv", ast.Mod: "mod", ast.Pow: "power"}
_CXX_CMPOPS = {ast.Eq: "==", ast.NotEq: "!=", ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">="}


def to_cxx(text: Any, rename: Callable[[str], str]) -> str:
    """A catalog expression as a C++17 expression with Python's semantics.

    Every parameter is read through catalog::num() (int64_t for integers,
    double for floats), so the C++ value equals what evaluate() computes;
    the generated model headers and the validator therefore agree.
    """
    if isinstance(text, bool):
        return "true" if text else "false"
    if isinstance(text, (int, float)):
        return _cxx_number(text)
    return _cxx(compile_expr(text).body, rename, str(text))


def _cxx_number(value: Any) -> str:
    if isinstance(value, float):
        return repr(value)
    return f"std::int64_t{{{value}}}"


def _cxx(node: ast.AST, rename: Callable[[str], str], src: str) -> str:
    def sub(n: ast.AST) -> str:
        return _cxx(n, rename, src)
    if isinstance(node, ast.Constant) and isinstance(node.value, bool):
        return "true" if node.value else "false"
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        return _cxx_number(node.value)
    if isinstance(node, ast.Constant) and isinstance(node.value, str) and '"' not in node.value \
            and "\\" not in node.value:
        return f'std::string("{node.value}")'
    if isinstance(node, ast.Name):
        if node.id in ("true", "false"):
            return node.id
        return f"catalog::num({rename(node.id)})"
    if isinstance(node, ast.BinOp) and type(node.op) in _CXX_BINOPS:
        return f"({sub(node.left)} {_CXX_BINOPS[type(node.op)]} {sub(node.right)})"
    if isinstance(node, ast.BinOp) and type(node.op) in _CXX_HELPER_BINOPS:
        return f"catalog::{_CXX_HELPER_BINOPS[type(node.op)]}({sub(node.left)}, {sub(node.right)})"
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        return f"(-{sub(node.operand)})"
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
        return f"(!{sub(node.operand)})"
    if isinstance(node, ast.BoolOp):
        op = " && " if isinstance(node.op, ast.And) else " || "
        return "(" + op.join(sub(v) for v in node.values) + ")"
    if isinstance(node, ast.Compare) and all(type(o) in _CXX_CMPOPS for o in node.ops):
        terms = [node.left] + list(node.comparators)
        parts = [f"({sub(a)} {_CXX_CMPOPS[type(op)]} {sub(b)})"
                 for a, op, b in zip(terms, node.ops, terms[1:])]
        return "(" + " && ".join(parts) + ")"
    if isinstance(node, ast.IfExp):
        return f"({sub(node.test)} ? {sub(node.body)} : {sub(node.orelse)})"
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in FUNCTIONS:
        return f"catalog::{node.func.id}(" + ", ".join(sub(a) for a in node.args) + ")"
    raise ExprError(f"expression '{src}' cannot be expressed in C++")
