"""rl_zoo3-style YAML configs, loaded without ever executing code.

A config maps env ids to hyperparameters, as in rl_zoo3 (``n_timesteps`` required,
``policy_kwargs`` as a string such as ``"dict(net_arch=[64, 64])"``, ``noise_type`` and
``noise_std``, ``normalize``, ``n_envs``, ``train_freq`` as a list). YAML is read with a
safe loader and the zoo's string fields by :func:`parse_value`, a restricted parser that
accepts literals, ``dict(...)`` and a few torch activation names, and refuses the rest.
"""

from __future__ import annotations

import ast
import difflib
from importlib import resources
from pathlib import Path
from typing import Any

import yaml
from torch import nn

ALGOS = ("ddpg", "td3", "sac", "tqc", "crossq")

ACTIVATIONS = ("ReLU", "Tanh", "ELU", "LeakyReLU", "SiLU", "GELU", "Sigmoid")
#: names a config string may use, mapped to what they stand for
ALLOWED_NAMES: dict[str, Any] = {
    "True": True, "False": False, "None": None,
    **{f"{prefix}{name}": getattr(nn, name) for prefix in ("nn.", "th.nn.", "torch.nn.") for name in ACTIVATIONS},
}
ALLOWED_HINT = f"True, False, None and nn.{{{','.join(ACTIVATIONS)}}} (also as th.nn.* or torch.nn.*)"


class ConfigError(ValueError):
    """A config, flag or id that cannot be used; the message says what and where."""


def parse_value(text: str) -> Any:
    """Parse a zoo-style value string safely: literals, lists, dicts, ``dict(k=v)``, allowed names.

    >>> parse_value("dict(net_arch=[64, 64], activation_fn=nn.ReLU)")
    {'net_arch': [64, 64], 'activation_fn': <class 'torch.nn.modules.activation.ReLU'>}
    """
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError:
        raise ConfigError(f"cannot parse {text!r}: not a Python literal") from None
    return _evaluate(tree.body, text)


def _evaluate(node: ast.AST, text: str) -> Any:
    if isinstance(node, ast.Constant):
        return node.value
    if isinstance(node, (ast.List, ast.Tuple)):
        items = [_evaluate(e, text) for e in node.elts]
        return items if isinstance(node, ast.List) else tuple(items)
    if isinstance(node, ast.Dict) and all(k is not None for k in node.keys):
        return {_evaluate(k, text): _evaluate(v, text) for k, v in zip(node.keys, node.values)}
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        value = _evaluate(node.operand, text)
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return -value if isinstance(node.op, ast.USub) else value
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "dict" and not node.args:
        if all(kw.arg is not None for kw in node.keywords):
            return {kw.arg: _evaluate(kw.value, text) for kw in node.keywords}
    if isinstance(node, (ast.Name, ast.Attribute)):
        name = ast.unparse(node)
        if name in ALLOWED_NAMES:
            return ALLOWED_NAMES[name]
        raise ConfigError(f"name {name!r} is not allowed in {text!r}; allowed names: {ALLOWED_HINT}")
    raise ConfigError(f"{ast.unparse(node)!r} is not allowed in {text!r}: only literals, lists, dicts, "
                      f"dict(key=value) and the names {ALLOWED_HINT}")


def parse_key_values(pairs: list[str] | None, flag: str) -> dict[str, Any]:
    """``["kp:5.0", "scale:linear"]`` -> ``{"kp": 5.0, "scale": "linear"}`` (bare words stay strings)."""
    result: dict[str, Any] = {}
    for pair in pairs or []:
        key, sep, text = pair.partition(":")
        if not sep or not key:
            raise ConfigError(f"{flag} takes key:value pairs, got {pair!r}")
        try:
            result[key] = parse_value(text)
        except ConfigError:
            if not text.isidentifier():
                raise
            result[key] = text
    return result


def is_int(value: Any) -> bool:
    """Whether a config value is an integer (YAML's ``true`` is not)."""
    return isinstance(value, int) and not isinstance(value, bool)


def packaged_config(algo: str) -> Path:
    """Path of the config shipped with the package for ``algo`` (``zoo_configs/<algo>.yml``)."""
    return Path(str(resources.files("sb3_vic.zoo_configs") / f"{algo}.yml"))


def load_yaml(path: str | Path) -> Any:
    """A YAML file, read safely; ConfigError names the file (and line) when it cannot be read or parsed."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as error:
        raise ConfigError(f"cannot read {path}: {error.strerror}") from None
    try:
        return yaml.safe_load(text)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        where = f", line {mark.line + 1}" if mark else ""
        raise ConfigError(f"malformed YAML in {path}{where}: {error.problem or error.context}") from None
    except yaml.YAMLError as error:
        raise ConfigError(f"malformed YAML in {path}: {error}") from None


def load_config(path: str | Path) -> dict[str, dict[str, Any]]:
    """Load a zoo config file safely; ConfigError names the file (and line) on failure."""
    config = load_yaml(path)
    if not isinstance(config, dict) or not all(isinstance(v, dict) for v in config.values()):
        raise ConfigError(f"{path} must map env ids to dicts of hyperparameters")
    return config


def entry_for(config: dict[str, dict[str, Any]], env_id: str, path: str | Path) -> dict[str, Any]:
    """The hyperparameters of ``env_id``; ConfigError with close matches if it has none."""
    if env_id not in config:
        close = difflib.get_close_matches(env_id, list(config), n=3, cutoff=0.6)
        hint = f"; close matches: {', '.join(close)}" if close else ""
        raise ConfigError(f"{path} has no entry for {env_id}{hint}")
    entry = dict(config[env_id])
    if "n_timesteps" not in entry:
        raise ConfigError(f"the entry for {env_id} in {path} lacks n_timesteps")
    return entry
