"""Every exported callable has type hints on each parameter and on its return (issue 20).

Exported: the names of ``igltut.__all__`` and ``igltut.operators.__all__``
and the public functions of ``igltut.io``; for a class, its ``__init__``,
``__call__``, public methods and properties (not what it inherits from
outside igltut, e.g. a NamedTuple's ``_make``). ``self`` and ``cls`` need
none. Callables igltut re-exports from elsewhere (``interact`` is
ipywidgets') are not igltut's to annotate.
"""

import importlib
import inspect

import pytest

MODULES = ("igltut", "igltut.operators", "igltut.io")


def _exported(module_name):
    module = importlib.import_module(module_name)
    names = getattr(module, "__all__", None)
    if names is None:  # igltut.io: its public functions
        names = [n for n, obj in vars(module).items()
                 if not n.startswith("_") and inspect.isfunction(obj) and obj.__module__ == module_name]
    for name in names:
        obj = getattr(module, name)
        if inspect.ismodule(obj) or not callable(obj) or not getattr(obj, "__module__", "").startswith("igltut"):
            continue
        if not inspect.isclass(obj):
            yield f"{module_name}.{name}", obj
            continue
        for attr, member in vars(obj).items():
            if attr.startswith("_") and attr not in ("__init__", "__call__"):
                continue
            if isinstance(member, property):
                member = member.fget
            elif isinstance(member, (staticmethod, classmethod)):
                member = member.__func__
            if inspect.isfunction(member):
                yield f"{module_name}.{name}.{attr}", member


EXPORTED = sorted({q: f for m in MODULES for q, f in _exported(m)}.items())


def missing_annotations(function):
    """The parameters (and ``"return"``) of ``function`` that have no type hint."""
    signature = inspect.signature(function)
    missing = [name for name, p in signature.parameters.items()
               if name not in ("self", "cls") and p.annotation is inspect.Parameter.empty]
    if signature.return_annotation is inspect.Signature.empty:
        missing.append("return")
    return missing


def test_the_list_covers_the_api():
    names = {q for q, _ in EXPORTED}
    for q in ("igltut.read_mesh", "igltut.plot", "igltut.Viewer.add_mesh", "igltut.operators.cotangent_laplacian",
              "igltut.operators.ARAP.__init__", "igltut.operators.ARAP.energies", "igltut.io.write_dmat"):
        assert q in names
    assert "igltut.interact" not in names
    assert len(names) > 100


def test_missing_annotations_names_what_lacks_a_hint():
    def f(a, b: int, *args, c=1, **kw) -> None: ...

    def g(self, x: int): ...

    assert missing_annotations(f) == ["a", "args", "c", "kw"]
    assert missing_annotations(g) == ["return"]


@pytest.mark.parametrize("qualname, function", EXPORTED, ids=[q for q, _ in EXPORTED])
def test_exported_callable_is_annotated(qualname, function):
    assert missing_annotations(function) == [], f"{qualname} lacks type hints"
