"""The Python package against the command line and the conventions it documents.

Run by ctest (label python) with PYTHONPATH=<build>/python, SEASTRIP_BINARY (the program) and
SEASTRIP_SOURCE_DIR (the repository) set.
"""

import csv
import os
import subprocess

import numpy as np
import pytest
import tomli_w
import xarray as xr

import seastrip

SOURCE = os.environ.get("SEASTRIP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("SEASTRIP_BINARY", "seastrip")
EXAMPLES = os.path.join(SOURCE, "examples")


def cli(*arguments):
    return subprocess.run([BINARY, *arguments], check=True, capture_output=True, text=True)


def csv_rows(path):
    with open(path) as handle:
        return list(csv.DictReader(line for line in handle if not line.startswith("#")))


def assert_same_arrays(ours, theirs):
    """Every variable and coordinate of `ours` equals `theirs` exactly (both Capytaine layout)."""
    assert set(ours.data_vars) == set(theirs.data_vars)
    for name in list(ours.data_vars) + list(ours.coords):
        assert ours[name].dims == theirs[name].dims, name
        if ours[name].dtype.kind in "fc":
            np.testing.assert_array_equal(ours[name].values, theirs[name].values, err_msg=name)
        else:
            assert list(ours[name].values) == list(theirs[name].values), name


def test_version_is_the_program_version():
    assert seastrip.__version__ == cli("--version").stdout.split()[1]
    assert seastrip.__git_describe__ in cli("--version").stdout


@pytest.mark.parametrize("command, case, function", [
    ("hydro2d", "hydro2d/midship.toml", seastrip.hydrodynamics),
    ("motions2d", "triangle-cylinder/triangle.toml", seastrip.motions2d),
    ("simulate2d", "triangle-cylinder/simulate.toml", seastrip.simulate2d),
    ("rao", "wigley-iii/wigley3.toml", seastrip.raos),
])
def test_bindings_give_the_numbers_of_the_command_line(tmp_path, command, case, function):
    path = os.path.join(EXAMPLES, case)
    netcdf = tmp_path / "result.nc"
    arguments = [command, path] if command != "hydro2d" else [command, "--case", path]
    cli(*arguments, "--quiet", "--out", str(netcdf))
    ours = function(path)
    assert_same_arrays(ours, seastrip.open_dataset(netcdf))
    assert ours.attrs["source"] == f"seastrip {seastrip.__version__} (git {seastrip.__git_describe__})"


def test_hydrostatics_and_sea_statistics_give_the_numbers_of_the_command_line(tmp_path):
    gz_csv = tmp_path / "gz.csv"
    cli("hydrostatics", os.path.join(EXAMPLES, "wigley-iii/wigley3.toml"), "--heel", "0:40:9", "--quiet", "--out", str(gz_csv))
    gz = seastrip.hydrostatics(os.path.join(EXAMPLES, "wigley-iii/wigley3.toml"), heel_deg=np.linspace(0, 40, 9))
    rows = csv_rows(gz_csv)
    np.testing.assert_allclose(gz.GZ.values, [float(r["gz"]) for r in rows], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(seastrip.degrees(gz.heel.values), [float(r["heel_deg"]) for r in rows], rtol=1e-12)
    sea_csv = tmp_path / "sea.csv"
    cli("sea", os.path.join(EXAMPLES, "s175/s175.toml"), "--quiet", "--out", str(sea_csv))
    sea = seastrip.sea_statistics(os.path.join(EXAMPLES, "s175/s175.toml"))
    for row in csv_rows(sea_csv):
        value = sea.significant_amplitude.sel(sea_state=row["sea"], response=row["quantity"]).item()
        assert value == pytest.approx(float(row["significant_amplitude"]), rel=1e-7)


def wigley_simulation_case():
    return {"hull": seastrip.wigley_hull("III", stations=15),
            "loading": {"draft": 0.1875, "kg": 0.12, "pitch_gyradius": 0.75},
            "numerics": {"panels": 12}, "environment": {"rho": 1000.0},
            "simulation": {"froude_number": 0.2, "wave": "regular", "wave_length_ratio": 1.25, "wave_amplitude": 0.01,
                           "duration": 8.0, "memory_frequencies": 32},
            "loads": {"cuts": [{"name": "midship", "x": 0.0}]}}


def test_a_case_given_as_a_dict_is_the_case_file(tmp_path):
    case = wigley_simulation_case()
    (tmp_path / "case.toml").write_text(tomli_w.dumps(case))
    cli("simulate", str(tmp_path / "case.toml"), "--quiet", "--out", str(tmp_path / "ts.nc"))
    ours = seastrip.simulate(case)
    assert_same_arrays(ours, seastrip.open_dataset(tmp_path / "ts.nc"))
    assert {"zeta", "surge", "heave", "pitch", "midship_shear", "midship_moment"} <= set(ours.data_vars)
    assert ours.time.attrs["units"] == "s"


def s175_case(**conditions):
    case = seastrip.load_case(os.path.join(EXAMPLES, "s175/s175.toml"))
    case["conditions"] = {"froude_numbers": [0.2], "headings_deg": [180.0, 90.0], "omega": [0.4, 0.6]}
    case["conditions"].update(conditions)
    return case


def test_ship_dataset_has_capytaines_names_and_dims():
    ds = seastrip.raos(s175_case())
    assert list(ds.radiating_dof.values) == ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    assert list(ds.influenced_dof.values) == list(ds.radiating_dof.values)
    assert ds.added_mass.dims[-2:] == ("radiating_dof", "influenced_dof")
    assert ds.radiation_damping.dims == ds.added_mass.dims
    for name in ("excitation_force", "Froude_Krylov_force", "diffraction_force"):
        assert ds[name].dims[-1] == "influenced_dof" and ds[name].dtype == complex, name
    assert ds.RAO.dims[-1] == "radiating_dof"
    assert ds.hydrostatic_stiffness.dims == ("influenced_dof", "radiating_dof")
    assert ds.inertia_matrix.dims == ("influenced_dof", "radiating_dof")
    assert "infinite_frequency_added_mass" in ds and "encounter_frequency" in ds
    np.testing.assert_allclose(ds.wave_direction.values, np.radians([180.0, 90.0]))
    for name in ("rho", "g", "water_depth", "forward_speed"):
        assert name in ds.coords, name
    assert ds.water_depth.item() == np.inf
    assert ds.attrs["Conventions"] == "CF-1.8" and ds.attrs["time_convention"].startswith("exp(-i omega t)")
    assert ds.omega.attrs["units"] == "rad/s" and ds.wave_direction.attrs["units"] == "rad"


def test_radiation_arrays_are_radiating_dof_first():
    # STF at speed (docs/theory/strip-theory.md, section 2): A35 - A53 = -2 U B33 / omega_e^2 and
    # B35 - B53 = 2 U A33, with A35 the heave force due to pitch: added_mass[Pitch, Heave].
    ds = seastrip.raos(s175_case(headings_deg=[180.0]))
    u = ds.forward_speed.item()
    assert u > 1.0
    at = dict(forward_speed=u, wave_direction=np.pi)
    a35 = ds.added_mass.sel(**at, radiating_dof="Pitch", influenced_dof="Heave")
    a53 = ds.added_mass.sel(**at, radiating_dof="Heave", influenced_dof="Pitch")
    b35 = ds.radiation_damping.sel(**at, radiating_dof="Pitch", influenced_dof="Heave")
    b53 = ds.radiation_damping.sel(**at, radiating_dof="Heave", influenced_dof="Pitch")
    a33 = ds.added_mass.sel(**at, radiating_dof="Heave", influenced_dof="Heave")
    b33 = ds.radiation_damping.sel(**at, radiating_dof="Heave", influenced_dof="Heave")
    omega_e = ds.encounter_frequency.sel(**at)
    np.testing.assert_allclose(a35 - a53, -2.0 * u * b33 / omega_e**2, rtol=1e-9)
    np.testing.assert_allclose(b35 - b53, 2.0 * u * a33, rtol=1e-9)


def test_complex_values_are_in_capytaines_time_convention(tmp_path):
    # The CSV keeps seastrip's exp(+i omega t); the dataset holds the complex conjugates.
    cli("hydro2d", "--case", os.path.join(EXAMPLES, "hydro2d/midship.toml"), "--quiet", "--out", str(tmp_path / "h.csv"))
    ds = seastrip.hydrodynamics(os.path.join(EXAMPLES, "hydro2d/midship.toml"))
    rows = csv_rows(tmp_path / "h.csv")
    fk = ds.Froude_Krylov_force.sel(influenced_dof="Heave").isel(wave_direction=0).values
    from_csv = np.array([float(r["F3_fk_re"]) + 1j * float(r["F3_fk_im"]) for r in rows])
    np.testing.assert_allclose(fk, np.conj(from_csv), rtol=1e-9)
    # Capytaine's long-wave limit: the heave exciting force tends to rho g B in phase with the
    # crest, the same in either convention.
    long_waves = seastrip.hydrodynamics(section=[[10.0, 0.0], [10.0, -8.0], [0.0, -8.0]], symmetric=True, omega=[0.05])
    force = long_waves.excitation_force.sel(influenced_dof="Heave").item()
    assert abs(force) == pytest.approx(1025.0 * 9.81 * 20.0, rel=0.02)
    assert abs(np.angle(force)) < 0.02


def test_a_netcdf_file_reads_back_as_the_dataset(tmp_path):
    path = tmp_path / "rao.nc"
    ds = seastrip.raos(s175_case(), outputs=[path, tmp_path / "rao.csv"])
    stored = xr.open_dataset(path)
    assert stored["excitation_force"].dims[0] == "complex"  # Capytaine's layout on disk
    assert list(stored.complex.values) == ["re", "im"]
    stored.close()
    assert_same_arrays(ds, seastrip.open_dataset(path))
    assert (tmp_path / "rao.csv").read_text().startswith("# seastrip ")


def test_offsets_from_arrays():
    box = {"hull": seastrip.offsets_hull(x=np.linspace(0.0, 30.0, 11),
                                         offsets=[[[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]] * 11, length=30.0),
           "loading": {"draft": 2.0, "kg": 1.5}, "environment": {"rho": 1000.0}}
    gz = seastrip.hydrostatics(box, heel_deg=[0.0, 5.0])
    assert gz.attrs["volume"] == pytest.approx(30.0 * 10.0 * 2.0, rel=1e-9)  # a box 30 x 10 x 2 m
    # Wall-sided GZ = sin(phi) (GM + BM tan^2(phi) / 2), BM = B^2 / (12 T)
    bm, gm = 10.0**2 / (12 * 2.0), 1.0 + 10.0**2 / (12 * 2.0) - 1.5
    phi = np.radians(5.0)
    assert gz.GZ.sel(heel=phi).item() == pytest.approx(np.sin(phi) * (gm + bm * np.tan(phi) ** 2 / 2), rel=1e-4)


def test_bad_input_raises_input_error_with_every_issue():
    case = s175_case()
    case["loading"]["gm"] = -1.0
    case["conditions"]["omega"] = [-0.5]
    case["numerics"] = {"panels": 3, "excitation": "guess"}
    with pytest.raises(seastrip.InputError) as raised:
        seastrip.raos(case)
    fields = {issue["field"] for issue in raised.value.issues}
    assert {"conditions.omega", "numerics.panels", "numerics.excitation"} <= fields
    assert "must be one of" in str(raised.value)
    assert all(issue["line"] == 0 for issue in raised.value.issues if issue["source"] == "case")
    with pytest.raises(seastrip.InputError, match="cannot open the case file"):
        seastrip.raos("/no/such/case.toml")
    with pytest.raises(seastrip.InputError, match=r"toml:\d+: field 'loading.kg'"):
        seastrip.raos(os.path.join(SOURCE, "python", "tests", "data", "bad_ship.toml"))


def read_wamit(stem, ulen, rho, g):
    """A small WAMIT reader written for this test (not seastrip's): the .1, .3 and .hst files as
    dimensional arrays, following the WAMIT manual's non-dimensional forms."""
    def rotations(i, j):
        return (i >= 3) + (j >= 3)

    with open(f"{stem}.1") as handle:  # rows of PER -1 and 0 have 4 fields, the others 5
        regular = np.array([row for row in (line.split() for line in handle) if len(row) == 5], dtype=float)
    periods = np.unique(regular[:, 0])[::-1]          # ascending frequency
    omega = 2 * np.pi / periods
    added_mass = np.zeros((len(periods), 6, 6))
    damping = np.zeros((len(periods), 6, 6))
    for period, i, j, a, b in regular:
        w = int(np.argmin(abs(periods - period)))
        i, j = int(i) - 1, int(j) - 1
        scale = rho * ulen ** (3 + rotations(i, j))
        added_mass[w, i, j] = a * scale
        damping[w, i, j] = b * scale * omega[w]
    three = np.loadtxt(f"{stem}.3", ndmin=2)
    headings = np.unique(three[:, 1])
    force = np.zeros((len(periods), len(headings), 6), dtype=complex)
    for period, beta, i, _, _, re, im in three:
        w = int(np.argmin(abs(periods - period)))
        h = int(np.argmin(abs(headings - beta)))
        force[w, h, int(i) - 1] = (re + 1j * im) * rho * g * ulen ** (2 if i <= 3 else 3)
    stiffness = np.zeros((6, 6))
    for i, j, c in np.loadtxt(f"{stem}.hst", ndmin=2):
        i, j = int(i) - 1, int(j) - 1
        stiffness[i, j] = c * rho * g * ulen ** (2 + rotations(i, j))
    return omega, headings, added_mass, damping, force, stiffness


def test_wamit_export_read_by_an_independent_reader(tmp_path):
    """The WAMIT files of `rao` hold the coefficients of the same run's xarray Dataset."""
    case = seastrip.load_case(os.path.join(EXAMPLES, "wigley-iii/wigley3.toml"))
    case["conditions"] = {"froude_numbers": [0.0], "headings_deg": [180.0, 90.0], "omega": "0.5:2.5:9"}
    case.pop("output", None)
    stem = tmp_path / "wigley"
    ulen = 3.0
    ds = seastrip.raos(case, outputs=[f"{stem}.{e}" for e in ("1", "3", "hst")], wamit_ulen=ulen)
    omega, headings, a, b, x, c = read_wamit(stem, ulen, float(ds.rho), float(ds.g))
    np.testing.assert_allclose(omega, ds.omega.values, rtol=1e-8)
    np.testing.assert_allclose(headings, seastrip.degrees(np.sort(ds.wave_direction.values)), rtol=1e-9)
    first = ds.isel(forward_speed=0, wave_direction=0)
    # The Dataset is [radiating_dof, influenced_dof]; WAMIT's I J are (force, motion).
    ours_a = first.added_mass.transpose("omega", "influenced_dof", "radiating_dof").values
    ours_b = first.radiation_damping.transpose("omega", "influenced_dof", "radiating_dof").values
    np.testing.assert_allclose(a, ours_a, rtol=1e-7, atol=1e-7 * abs(ours_a).max())
    np.testing.assert_allclose(b, ours_b, rtol=1e-7, atol=1e-7 * abs(ours_b).max())
    # Both exp(+i omega t) in WAMIT; the Dataset is in Capytaine's exp(-i omega t).
    ours_x = np.conj(ds.excitation_force.isel(forward_speed=0).sortby("wave_direction")
                     .transpose("omega", "wave_direction", "influenced_dof").values)
    np.testing.assert_allclose(x, ours_x, rtol=1e-7, atol=1e-7 * abs(ours_x).max())
    np.testing.assert_allclose(c, ds.hydrostatic_stiffness.transpose("influenced_dof", "radiating_dof").values,
                               rtol=1e-7, atol=1e-7 * abs(c).max())


def capytaine_style_file(ds, path):
    """`ds` (a zero-speed rao Dataset) saved as Capytaine saves its datasets: no forward_speed
    dimension, radiation over (omega, radiating_dof, influenced_dof), complex values split along
    a *last* dimension `complex`, the dof names as strings, a capytaine_version attribute."""
    zero = ds.isel(forward_speed=0, drop=True)
    out = xr.Dataset(
        {"added_mass": zero.added_mass.isel(wave_direction=0, drop=True).transpose("omega", "radiating_dof", "influenced_dof"),
         "radiation_damping": zero.radiation_damping.isel(wave_direction=0, drop=True)
         .transpose("omega", "radiating_dof", "influenced_dof"),
         "hydrostatic_stiffness": zero.hydrostatic_stiffness,
         "inertia_matrix": zero.inertia_matrix},
        coords={"rho": float(ds.rho), "g": float(ds.g), "water_depth": np.inf, "forward_speed": 0.0},
        attrs={"capytaine_version": "2.2"})
    for name in ("excitation_force", "Froude_Krylov_force", "diffraction_force"):
        force = zero[name].transpose("omega", "wave_direction", "influenced_dof")
        out[name] = xr.concat([force.real, force.imag], dim="complex").transpose(..., "complex")
    out = out.assign_coords(complex=["re", "im"])
    out.to_netcdf(path, engine="netcdf4")


def test_a_capytaine_dataset_is_a_database(tmp_path):
    """`[hydrodynamics] database = "x.nc"` with Capytaine's layout gives the RAOs of the strips it
    came from (dimension order, complex dimension and time convention handled by name)."""
    case = seastrip.load_case(os.path.join(EXAMPLES, "wigley-iii/wigley3.toml"))
    case["conditions"] = {"froude_numbers": [0.0], "headings_deg": [180.0, 135.0, 90.0], "omega": "0.8:3.0:12"}
    case.pop("output", None)
    native = seastrip.raos(case)
    capytaine_style_file(native, tmp_path / "wigley_capytaine.nc")
    case["hydrodynamics"] = {"database": str(tmp_path / "wigley_capytaine.nc")}
    imported = seastrip.raos(case)
    assert "wigley_capytaine.nc" in imported.attrs["hydrodynamics"]
    scale = abs(native.RAO).max(dim=["forward_speed", "wave_direction", "omega"])
    difference = abs(imported.RAO - native.RAO).max(dim=["forward_speed", "wave_direction", "omega"])
    assert float((difference / np.maximum(scale, 1e-300)).max()) < 1e-6
