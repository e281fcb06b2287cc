"""A tiny safe expression language for catalog formulas and checks.

Catalog entries write things like ``window * window - 1 <= 64`` or
``ceil(max_width / 1024)``; we evaluate them over the parameter values with a
whitelist of AST nodes so that a catalog file can never run arbitrary code.
"""
from __future__ import annotations

import ast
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
}


class ExprError(ValueError):
    pass


def compile_expr(text: str) -> ast.Expression:
    try:
        tree = ast.parse(str(text), mode="eval")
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
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float, bool)):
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
