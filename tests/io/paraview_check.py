"""Load a sedem XDMF run index with every ParaView XDMF reader and check time steps and counts.

usage: pvpython paraview_check.py RUN.xdmf TIMES DISCS SEGMENTS
  e.g. pvpython paraview_check.py /abs/path/run.xdmf 0,100,200 0,30,60 3,3,3
Give an absolute path: ParaView 5.11's Xdmf3 readers mis-join a bare file name with the .h5 name.
Exit status 0 when every reader reports the expected time steps and, at each, the expected disc
(point) and segment (cell) counts.
"""
import sys

from paraview import servermanager as sm
from paraview.simple import Delete, OpenDataFile, XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT


def leaves(d):
    if d is None:
        return []
    if d.IsA("vtkMultiPieceDataSet"):
        return sum((leaves(d.GetPiece(i)) for i in range(d.GetNumberOfPieces())), [])
    if d.IsA("vtkMultiBlockDataSet"):
        return sum((leaves(d.GetBlock(i)) for i in range(d.GetNumberOfBlocks())), [])
    return [d]


def main(path, times, discs, segments):
    ok = True
    readers = [("default (OpenDataFile)", lambda: OpenDataFile(path)),
               ("XDMFReader", lambda: XDMFReader(FileNames=[path])),
               ("Xdmf3ReaderS", lambda: Xdmf3ReaderS(FileName=[path])),
               ("Xdmf3ReaderT", lambda: Xdmf3ReaderT(FileName=[path]))]
    for name, make in readers:
        r = make()
        tv = r.TimestepValues
        got_times = list(tv) if hasattr(tv, "__len__") else [tv]
        line = f"{name} [{r.GetXMLName()}]: times {got_times}"
        if got_times != times:
            ok = False
            line += f" (expected {times})"
        for t, nd, ns in zip(times, discs, segments):
            r.UpdatePipeline(t)
            parts = leaves(sm.Fetch(r))
            point_sets = [p for p in parts if p.GetPointData().GetArray("radius") is not None]
            line_sets = [p for p in parts if p.GetCellData().GetArray("segment_body") is not None]
            got_d = sum(p.GetNumberOfPoints() for p in point_sets)
            got_s = sum(p.GetNumberOfCells() for p in line_sets)
            line += f"; t={t:g}: {got_d} discs, {got_s} segments"
            if got_d != nd or got_s != ns:
                ok = False
                line += f" (expected {nd}, {ns})"
        print(line)
        Delete(r)
    print("PARAVIEW CHECK", "PASSED" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    nums = [[float(v) for v in a.split(",")] for a in sys.argv[2:5]]
    sys.exit(main(sys.argv[1], nums[0], [int(v) for v in nums[1]], [int(v) for v in nums[2]]))
