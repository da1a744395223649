#!/usr/bin/env python3
"""Fixtures for the matrix-file readers (crates/beatlab/src/model/matrix_file).

Writes crates/beatlab-tests/tests/fixtures/matrices/, read by
crates/beatlab-tests/tests/matrix_files.rs:

- the 5 × 5 symmetric positive definite matrix (0-based i, j)

      SPD[i][j] = 2 + 1/(2i + 1)     if i == j
                  -1/(i + j + 1)     if 1 <= |i - j| <= 2
                  0                  otherwise

  (diagonally dominant, hence SPD) written by scipy.io.mmwrite as
  coordinate symmetric, coordinate general, array general and array
  symmetric, and by numpy as .npy in C and Fortran order (format versions
  1.0, 2.0 and 3.0);
- the 5 × 5 integer matrix INT[i][j] = 10 if i == j, -(i + j + 1) if
  |i - j| == 1, else 0, as a coordinate integer file and as .npy in '<i8',
  '<i4' and '<f4' (all exact);
- a hand-written coordinate file with duplicate entries, whose reference is
  what scipy.io.mmread makes of it (duplicates summed);
- malformed .mtx and .npy files, each with where the reader must locate
  the problem ("line L" or "byte B") and a phrase its message must contain.

reference.json holds, for every valid file, the dense reference (values
printed with repr, which round-trips), whether the reader returns it sparse
and its nnz; and for every malformed file the expected place and reason.

Regenerate (from the repository root):
    python3 -m venv /work/venv && /work/venv/bin/pip install numpy scipy
    /work/venv/bin/python tools/make_matrix_fixtures.py
"""
import json
import os

import numpy as np
import scipy.io as sio
import scipy.sparse as sp

OUT = os.path.join(os.path.dirname(__file__), "..", "crates", "beatlab-tests", "tests", "fixtures", "matrices")
N = 5


def spd():
    a = np.zeros((N, N))
    for i in range(N):
        for j in range(N):
            if i == j:
                a[i, j] = 2 + 1 / (2 * i + 1)
            elif abs(i - j) <= 2:
                a[i, j] = -1 / (i + j + 1)
    return a


def integer():
    a = np.zeros((N, N), dtype=np.int64)
    for i in range(N):
        for j in range(N):
            if i == j:
                a[i, j] = 10
            elif abs(i - j) == 1:
                a[i, j] = -(i + j + 1)
    return a


def path(name):
    return os.path.join(OUT, name)


def write_text(name, text):
    with open(path(name), "wb") as f:
        f.write(text.encode() if isinstance(text, str) else text)


def npy_data_offset(name):
    """Byte offset of the data of a .npy file."""
    with open(path(name), "rb") as f:
        version = np.lib.format.read_magic(f)
        if version == (1, 0):
            np.lib.format.read_array_header_1_0(f)
        else:
            np.lib.format.read_array_header_2_0(f)
        return f.tell()


def descr_offset(name):
    """Byte offset of the value of 'descr' in a .npy header."""
    with open(path(name), "rb") as f:
        data = f.read(4096)
    return data.index(b"'descr': ") + len(b"'descr': ")


def shape_offset(name):
    with open(path(name), "rb") as f:
        data = f.read(4096)
    return data.index(b"'shape': ") + len(b"'shape': ")


# Malformed Matrix Market files: name, text, line, reason.
HEADER = "%%MatrixMarket matrix coordinate real general\n"
SYM = "%%MatrixMarket matrix coordinate real symmetric\n"
BAD_MTX = [
    ("bad_banner.mtx", "%MatrixMarket matrix coordinate real general\n3 3 1\n1 1 1\n", 1,
     "starts with `%%MatrixMarket`"),
    ("pattern.mtx", "%%MatrixMarket matrix coordinate pattern general\n3 3 1\n1 1\n", 1,
     "field `pattern` is not supported; allowed: real, double, integer"),
    ("complex.mtx", "%%MatrixMarket matrix coordinate complex general\n3 3 1\n1 1 1 0\n", 1,
     "field `complex` is not supported; allowed: real, double, integer"),
    ("hermitian.mtx", "%%MatrixMarket matrix coordinate real hermitian\n3 3 1\n1 1 1\n", 1,
     "symmetry `hermitian` is not supported; allowed: general, symmetric"),
    ("skew_symmetric.mtx", "%%MatrixMarket matrix array real skew-symmetric\n2 2\n1\n", 1,
     "symmetry `skew-symmetric` is not supported; allowed: general, symmetric"),
    ("vector.mtx", "%%MatrixMarket vector coordinate real general\n3 1\n1 1\n", 1,
     "object `vector` is not supported; allowed: matrix"),
    ("missing_size.mtx", HEADER + "% only comments\n%\n", 4,
     "expected the size line `rows columns entries`, found the end of the file"),
    ("bad_size.mtx", HEADER + "% rows and columns only\n3 3\n1 1 1\n", 3,
     "expected 3 integers `rows columns entries`, found 2 fields"),
    ("non_square.mtx", HEADER + "3 4 1\n1 1 1\n", 2,
     "the matrix is 3 × 4; only square matrices are read"),
    ("huge_dimension.mtx", HEADER + "1000000000000 1000000000000 1000000000000\n1 1 1\n", 2,
     "rows = 1000000000000 is too large; at most 10000000 are read"),
    ("huge_entries.mtx", HEADER + "5 5 999999999\n1 1 1\n2 2 1\n", 4,
     "the file ends after 2 entries, but the size line (line 2) announces 999999999"),
    ("too_few.mtx", HEADER + "3 3 4\n1 1 1\n2 2 1\n% gap\n\n3 3 1\n", 7,
     "the file ends after 3 entries, but the size line (line 2) announces 4"),
    ("too_many.mtx", HEADER + "%\n3 3 2\n1 1 1\n2 2 1\n3 3 1\n", 6,
     "entry \"3 3 1\" is one too many: the size line (line 3) announces 2 entries"),
    ("index_zero.mtx", HEADER + "3 3 2\n1 1 1\n0 1 1.5\n", 4,
     "row index 0 is out of range; allowed: 1 to 3"),
    ("index_too_big.mtx", HEADER + "3 3 2\n1 1 1\n2 4 1.5\n", 4,
     "column index 4 is out of range; allowed: 1 to 3"),
    ("non_numeric.mtx", HEADER + "3 3 2\n1 1 1\n2 1 1,5\n", 4,
     "`1,5` is not a real number"),
    ("nan.mtx", HEADER + "3 3 2\n1 1 1\n2 2 nan\n", 4,
     "value `nan` is not finite"),
    ("inf.mtx", SYM + "3 3 2\n1 1 1\n3 3 -Inf\n", 4,
     "value `-Inf` is not finite"),
    ("upper_triangle.mtx", SYM + "3 3 3\n1 1 1\n2 1 0.5\n1 3 0.5\n", 5,
     "row 1, column 3 is in the upper triangle, but the file is declared symmetric"),
    ("missing_value.mtx", HEADER + "3 3 2\n1 1 1\n2 1\n", 4,
     "entry \"2 1\" has 2 fields; expected 3: `row column value`"),
    ("float_index.mtx", HEADER + "3 3 1\n1.0 1 1\n", 3,
     "`1.0` is not a row index (an integer ≥ 1)"),
    ("integer_field_real_value.mtx", "%%MatrixMarket matrix coordinate integer general\n2 2 1\n1 1 1.5\n", 3,
     "`1.5` is not an integer"),
    ("array_too_few.mtx", "%%MatrixMarket matrix array real general\n2 2\n1\n2\n3\n", 5,
     "the file ends after 3 entries, but the size line (line 2) announces 4"),
    ("array_symmetric_too_many.mtx", "%%MatrixMarket matrix array real symmetric\n2 2\n1\n2\n3\n4\n", 6,
     "entry \"4\" is one too many: the size line (line 2) announces 3 entries"),
    ("not_utf8.mtx", b"%%MatrixMarket matrix coordinate real general\n% caf\xe9\n1 1 1\n1 1 1\n", 2,
     "the file is not UTF-8 text"),
]


def main():
    os.makedirs(OUT, exist_ok=True)
    for f in os.listdir(OUT):
        if f.endswith((".mtx", ".npy", ".json")):
            os.remove(path(f))
    a, b = spd(), integer()
    files = {}

    def valid(name, matrix, sparse):
        files[name] = {"matrix": matrix, "sparse": sparse}

    sio.mmwrite(path("spd_coordinate_symmetric.mtx"), sp.coo_matrix(a), field="real", symmetry="symmetric")
    valid("spd_coordinate_symmetric.mtx", "spd", True)
    sio.mmwrite(path("spd_coordinate_general.mtx"), sp.coo_matrix(a), field="real", symmetry="general")
    valid("spd_coordinate_general.mtx", "spd", True)
    sio.mmwrite(path("spd_array_general.mtx"), a, field="real", symmetry="general")
    valid("spd_array_general.mtx", "spd", False)
    sio.mmwrite(path("spd_array_symmetric.mtx"), a, field="real", symmetry="symmetric")
    valid("spd_array_symmetric.mtx", "spd", False)
    np.save(path("spd_c.npy"), np.ascontiguousarray(a))
    valid("spd_c.npy", "spd", False)
    np.save(path("spd_fortran.npy"), np.asfortranarray(a))
    valid("spd_fortran.npy", "spd", False)
    for version in [(2, 0), (3, 0)]:
        name = f"spd_v{version[0]}.npy"
        with open(path(name), "wb") as f:
            np.lib.format.write_array(f, np.asfortranarray(a), version=version)
        valid(name, "spd", False)

    sio.mmwrite(path("int_coordinate_general.mtx"), sp.coo_matrix(b), field="integer", symmetry="general")
    valid("int_coordinate_general.mtx", "int", True)
    for dtype in ["<i8", "<i4", "<f4"]:
        name = f"int_{dtype[1:]}.npy"
        np.save(path(name), b.astype(dtype))
        valid(name, "int", False)

    dup = HEADER + "% duplicates are summed\n3 3 5\n1 1 1.5\n3 2 2\n1 1 0.25\n3 2 -2\n2 3 7\n"
    write_text("duplicates.mtx", dup)
    valid("duplicates.mtx", "duplicates", True)
    duplicates = sio.mmread(path("duplicates.mtx")).toarray()

    matrices = {"spd": a, "int": b.astype(float), "duplicates": duplicates}
    for name, entry in files.items():
        m = matrices[entry["matrix"]]
        # nnz as the reader counts it: stored entries of the canonical sparse
        # form (explicit zeros kept), non-zero values of a dense one.
        if entry["sparse"]:
            coo = sio.mmread(path(name)).tocsr()
            coo.sum_duplicates()
            entry["nnz"] = int(coo.nnz)
        else:
            entry["nnz"] = int(np.count_nonzero(m))
        back = sio.mmread(path(name)) if name.endswith(".mtx") else np.load(path(name))
        back = back.toarray() if sp.issparse(back) else back
        assert np.array_equal(np.asarray(back, dtype=float), m), name

    errors = {}
    for name, text, line, reason in BAD_MTX:
        write_text(name, text)
        errors[name] = {"at": f"line {line}", "reason": reason}

    np.save(path("big_endian.npy"), a.astype(">f8"))
    errors["big_endian.npy"] = {"at": f"byte {descr_offset('big_endian.npy')}", "reason": "big-endian data is not read"}
    obj = np.empty((2, 2), dtype=object)
    obj[:] = [[1.0, None], [None, 1.0]]
    np.save(path("object.npy"), obj, allow_pickle=True)
    errors["object.npy"] = {"at": f"byte {descr_offset('object.npy')}", "reason": "object arrays"}
    np.save(path("complex.npy"), a.astype(np.complex128))
    errors["complex.npy"] = {"at": f"byte {descr_offset('complex.npy')}", "reason": "dtype '<c16' is not supported"}
    np.save(path("not_square.npy"), a[:, :4])
    errors["not_square.npy"] = {"at": f"byte {shape_offset('not_square.npy')}", "reason": "the array is 5 × 4"}
    np.save(path("three_d.npy"), np.zeros((2, 2, 2)))
    errors["three_d.npy"] = {"at": f"byte {shape_offset('three_d.npy')}", "reason": "3 dimensions"}
    with open(path("spd_c.npy"), "rb") as f:
        whole = f.read()
    write_text("truncated.npy", whole[:-8])
    errors["truncated.npy"] = {"at": f"byte {npy_data_offset('truncated.npy')}",
                               "reason": "the data has 192 bytes, but shape and dtype need 200"}
    c = a.copy()
    c[1, 2] = np.nan
    np.save(path("nan.npy"), c)
    at = npy_data_offset("nan.npy") + 8 * (1 * N + 2)
    errors["nan.npy"] = {"at": f"byte {at}", "reason": "value at row 2, column 3 is NaN"}
    write_text("not_npy.npy", "%%MatrixMarket matrix array real general\n1 1\n1\n")
    errors["not_npy.npy"] = {"at": "byte 0", "reason": "not a .npy file"}

    reference = {
        "about": "written by tools/make_matrix_fixtures.py; see its docstring",
        "matrices": {k: [[float(x) for x in row] for row in v] for k, v in matrices.items()},
        "files": files,
        "errors": errors,
    }
    with open(path("reference.json"), "w") as f:
        json.dump(reference, f, indent=1, sort_keys=True)
        f.write("\n")
    print(f"{len(files)} valid and {len(errors)} malformed files in {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
