"""seastrip: motions and loads of ships and floating bodies in waves, from Python.

Every analysis takes a case: a path to a TOML case file, or a dict with the same tables and keys
(docs/user-guide.md documents them; ``load_case`` reads a file into such a dict), and returns an
``xarray.Dataset`` laid out as Capytaine's: ``omega``, ``wave_direction`` [rad],
``radiating_dof`` / ``influenced_dof`` named Surge..Yaw (Sway, Heave, Roll for a section),
``added_mass``, ``radiation_damping``, ``excitation_force``, ``Froude_Krylov_force``,
``diffraction_force``, ``hydrostatic_stiffness``, ``inertia_matrix``, coordinates ``rho``, ``g``,
``water_depth``; complex amplitudes in Capytaine's time convention exp(-i omega t) (the complex
conjugates of seastrip's exp(+i omega t) CSV and C++ values). ``outputs=`` writes the files the
command line writes (CSV, netCDF). Bad input raises ``InputError`` (``.issues``: every problem,
with the key and the rule); numerical failure ``NumericalError``.

    >>> import seastrip
    >>> ds = seastrip.hydrodynamics(section=[[10, 0], [10, -8], [0, -8]], symmetric=True,
    ...                             omega=[0.5, 1.0])
    >>> ds.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave")
"""

import copy
import math
import os
import tomllib

import numpy as np
import tomli_w
import xarray as xr

from . import _seastrip
from ._seastrip import InputError, NumericalError

__version__ = _seastrip.version()
__git_describe__ = _seastrip.git_describe()

__all__ = ["__version__", "InputError", "NumericalError", "load_case", "open_dataset", "merge_complex_values",
           "hydrodynamics", "motions2d", "simulate2d", "hydrostatics", "raos", "sea_statistics", "simulate",
           "wigley_hull", "offsets_hull", "seaway_hull", "degrees"]


def load_case(path):
    """The tables of a TOML case file as a dict (file names in it stay relative to the file)."""
    with open(path, "rb") as handle:
        case = tomllib.load(handle)
    case["__directory__"] = os.path.dirname(os.path.abspath(path))
    return case


def _plain(value):
    """Numpy arrays and numbers as the lists and floats TOML can hold."""
    if isinstance(value, dict):
        return {key: _plain(item) for key, item in value.items() if item is not None}
    if isinstance(value, (list, tuple)):
        return [_plain(item) for item in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    return value


def _case(case):
    """The compiled module's Case of a path or a dict."""
    if isinstance(case, (str, os.PathLike)):
        path = os.fspath(case)
        try:
            with open(path, encoding="utf-8") as handle:
                text = handle.read()
        except OSError as error:
            failure = InputError(f"{path}: cannot open the case file ({error.strerror})")
            failure.issues = [{"source": path, "line": 0, "field": "", "value": "", "rule": "cannot open the case file",
                               "message": str(failure)}]
            raise failure from None
        return _seastrip.Case(text, path, os.path.dirname(os.path.abspath(path)), True)
    if not isinstance(case, dict):
        raise TypeError("a case is a path to a TOML file or a dict of its tables")
    tables = copy.deepcopy(case)
    directory = tables.pop("__directory__", os.getcwd())
    return _seastrip.Case(tomli_w.dumps(_plain(tables)), "case", directory, False)


def _outputs(outputs):
    if outputs is None:
        return []
    if isinstance(outputs, (str, os.PathLike)):
        return [os.fspath(outputs)]
    return [os.fspath(path) for path in outputs]


def _dataset(layout):
    """An xarray.Dataset from the compiled layout (coordinates, variables, attributes)."""
    coords = {name: (name, values, attrs) for name, (values, attrs) in layout["coords"].items()}
    data_vars = {}
    for name, (dims, values, attrs) in layout["variables"].items():
        if name in layout["scalar_coords"]:
            coords[name] = ((), values.reshape(()).item(), attrs)
        else:
            data_vars[name] = (tuple(dims), values, attrs)
    dataset = xr.Dataset(data_vars, coords=coords, attrs=layout["attrs"])
    for name, (values, _) in layout["coords"].items():
        if isinstance(values, list):  # labels (dof names): object strings, as Capytaine's
            dataset[name] = dataset[name].astype(object)
    if layout.get("warnings"):
        dataset.attrs["warnings"] = "\n".join(layout["warnings"])
    return dataset


def merge_complex_values(dataset):
    """Variables stored with a leading ``complex`` dimension [re, im] (netCDF files of seastrip and
    Capytaine) as complex arrays; other variables unchanged."""
    if "complex" not in dataset.dims:
        return dataset
    merged = dataset.copy()
    for name in list(dataset.data_vars):
        variable = dataset[name]
        if "complex" in variable.dims:
            merged[name] = variable.sel(complex="re", drop=True) + 1j * variable.sel(complex="im", drop=True)
            merged[name].attrs = variable.attrs
    return merged.drop_vars("complex")


def open_dataset(path):
    """A seastrip (or Capytaine) netCDF file as an xarray.Dataset with complex variables."""
    with xr.open_dataset(path) as stored:
        dataset = stored.load()
    return merge_complex_values(dataset)


def _section_case(case, section, symmetric, omega, heading_deg, tables):
    if case is not None:
        return case
    if section is None:
        raise TypeError("give a case, or the section's points (section=[[y, z], ...])")
    built = {"section": {"points": np.asarray(section, dtype=float), "symmetric": bool(symmetric)},
             "waves": {"heading_deg": float(heading_deg)}}
    if omega is not None:
        built["frequencies"] = {"values": np.atleast_1d(np.asarray(omega, dtype=float))}
    built.update(tables)
    return built


def hydrodynamics(case=None, *, section=None, symmetric=False, omega=None, heading_deg=90.0, outputs=None, **tables):
    """Added mass, damping and exciting forces of a 2D section per unit length (``seastrip hydro2d``).

    Either a hydro2d case (path or dict), or the section's points ``section=[[y, z], ...]`` (a
    full contour starboard waterline -> keel -> port waterline, or with ``symmetric=True`` a
    half-section waterline -> keel), the wave frequencies ``omega`` [rad/s] and further tables as
    keyword arguments (``numerics={"panels": 60}``, ``environment={"rho": 1000.0}``).
    """
    built = _section_case(case, section, symmetric, omega, heading_deg, tables)
    return _dataset(_seastrip.hydro2d(_case(built), _outputs(outputs)))


def motions2d(case, *, outputs=None):
    """Sway, heave and roll RAOs of a floating section in regular waves (``seastrip motions2d``)."""
    return _dataset(_seastrip.motions2d(_case(case), _outputs(outputs)))


def simulate2d(case, *, outputs=None):
    """Time-domain motions of a section (``seastrip simulate2d``): a Dataset over ``time``."""
    return _dataset(_seastrip.simulate2d(_case(case), _outputs(outputs)))


def hydrostatics(case, *, heel_deg=None, outputs=None):
    """Hydrostatics (attributes) and the GZ curve over ``heel`` [rad] of a ship (``seastrip hydrostatics``);
    ``heel_deg``: the heel angles [deg], default 0 to 80 in steps of 5."""
    heels = [] if heel_deg is None else [float(h) for h in np.atleast_1d(heel_deg)]
    return _dataset(_seastrip.hydrostatics(_case(case), heels, _outputs(outputs)))


def raos(case, *, outputs=None, wamit_ulen=None):
    """Coefficients, exciting forces and RAOs of a ship over speeds, wave directions and
    frequencies (``seastrip rao``): strip theory, or the case's [hydrodynamics] database.

    ``outputs``: files by extension, .csv, .nc and the WAMIT files .1, .3, .3fk, .3sc, .hst
    (non-dimensional with ``wamit_ulen`` [m], default the case's output.wamit_ulen, else 1)."""
    ulen = None if wamit_ulen is None else float(wamit_ulen)
    return _dataset(_seastrip.raos(_case(case), _outputs(outputs), ulen))


def sea_statistics(case, *, outputs=None):
    """Spectral statistics of the case's [[sea_states]] (``seastrip sea``)."""
    return _dataset(_seastrip.sea_statistics(_case(case), _outputs(outputs)))


def simulate(case, *, outputs=None):
    """Time-domain motions and loads of a ship at speed (``seastrip simulate``): a Dataset over ``time``."""
    return _dataset(_seastrip.simulate(_case(case), _outputs(outputs)))


def wigley_hull(model="III", stations=41):
    """The [hull] table of Journee's Wigley hull I-IV (model scale, L = 3 m)."""
    return {"generator": "wigley", "model": model, "stations": int(stations)}


def offsets_hull(x, offsets, length, deck_height=None):
    """The [hull] table of offsets given as arrays: ``x`` [m from the aft perpendicular] of each
    station and, per station, an array of (y half-breadth, z above base) from the keel to the deck."""
    stations = []
    for position, points in zip(np.asarray(x, dtype=float), offsets):
        points = np.asarray(points, dtype=float)
        stations.append({"x": float(position), "y": points[:, 0], "z": points[:, 1]})
    table = {"offsets": stations, "length": float(length)}
    if deck_height is not None:
        table["deck_height"] = float(deck_height)
    return table


def seaway_hull(path, deck_height=None):
    """The [hull] table of a SEAWAY offsets file."""
    table = {"file": os.path.abspath(path)}
    if deck_height is not None:
        table["deck_height"] = float(deck_height)
    return table


def degrees(radians):
    """Radians to degrees, for wave_direction and heel coordinates."""
    return radians * 180.0 / math.pi
