"""pytest: the VTK series beside a run file (docs/output-format.md, "VTK series") reads in meshio
with the same discs, values and boundary as the HDF5 snapshots, and its .pvd lists every snapshot
at its time. SEDEM_RUN_H5 names the run file (tests/io/write_sample_run.cpp writes it)."""
import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest

h5py = pytest.importorskip("h5py")
meshio = pytest.importorskip("meshio")

RUN = os.environ.get("SEDEM_RUN_H5", "")


@pytest.fixture(scope="module")
def run():
    if not os.path.isfile(RUN):
        pytest.skip("SEDEM_RUN_H5 is not a run file")
    return RUN


def collection(run):
    pvd = os.path.splitext(run)[0] + ".pvd"
    root = ET.parse(pvd).getroot()
    assert root.get("type") == "Collection"
    return [(float(d.get("timestep")), os.path.join(os.path.dirname(pvd), d.get("file")))
            for d in root.iter("DataSet")]


def test_collection_lists_every_snapshot(run):
    entries = collection(run)
    with h5py.File(run, "r") as f:
        assert f.attrs["vtk_series"] == 1
        names = sorted(f["snapshots"])
        assert len(entries) == len(names)
        for (t, path), name in zip(entries, names):
            assert t == f["snapshots"][name].attrs["time_ka"]
            assert os.path.isfile(path)


def test_meshio_reads_the_discs_and_boundary(run):
    with h5py.File(run, "r") as f:
        for (t, path), name in zip(collection(run), sorted(f["snapshots"])):
            g = f["snapshots"][name]
            mesh = meshio.read(path)
            n = g["id"].shape[0]
            m = g["boundary/segment_body"].shape[0]
            assert mesh.points.shape == (n + 2 * m, 3)
            assert np.array_equal(mesh.points[:n, 0], g["x"][()])
            assert np.array_equal(mesh.points[:n, 1], g["z"][()])
            assert np.array_equal(mesh.points[n:, :2].reshape(m, 4), g["boundary/segments"][()])
            cells = {c.type: c.data for c in mesh.cells}
            assert cells.get("vertex", np.empty((0, 1))).shape[0] == n
            assert cells["line"].shape == (m, 2)
            assert np.array_equal(mesh.point_data["radius"][:n], g["radius"][()])
            assert np.all(np.isnan(mesh.point_data["radius"][n:]))
            assert np.array_equal(mesh.point_data["id"][:n], g["id"][()])
            assert np.array_equal(mesh.point_data["material"][:n], g["material"][()])
            assert np.array_equal(mesh.point_data["velocity"][:n, 1], g["vz"][()])
            assert np.array_equal(mesh.point_data["deposition_time_ka"][:n], g["deposition_time_ka"][()])
            assert float(mesh.field_data["time_ka"][0]) == t
