#!/usr/bin/env python3
"""Write galata's CAREX/DAREX data files from the SLICOT benchmark data files.

Run once by hand (the build never runs it):
    python3 convert_slicot_data.py <dir with BB01*.dat, BB02*.dat and LICENSE> <output dir>

The SLICOT files are read the way SLICOT's BB01AD and BB02AD read them: Fortran list-directed
READ statements, each starting on a new record, taking as many values as its list needs from as
many records as it takes, and discarding the rest of its last record. The script checks that no
value is discarded and that every record is consumed, so the files are known to hold exactly
what the routines read. Values are copied as text (the Fortran exponent letter D becomes E), so
no rounding happens here; the assembly that BB01AD/BB02AD do in code (constants, transposes,
packed storage) is done by galata's C++ generators, not here.
"""
import os
import re
import sys


class ListDirectedFile:
    def __init__(self, path):
        with open(path) as f:
            self.records = [line.split() for line in f.read().splitlines()]
        self.next_record = 0
        self.path = path

    def read(self, count):
        """One READ statement with `count` items: returns the value texts."""
        values = []
        while len(values) < count:
            if self.next_record >= len(self.records):
                raise ValueError(f"{self.path}: end of file with {count - len(values)} values missing")
            record = self.records[self.next_record]
            self.next_record += 1
            take = record[: count - len(values)]
            if len(take) < len(record):
                raise ValueError(f"{self.path}:{self.next_record}: READ discards {len(record) - len(take)} values")
            values.extend(take)
        for v in values:
            if "*" in v or "," in v or "/" in v:
                raise ValueError(f"{self.path}: unsupported list-directed item {v!r}")
        return [normalise(v) for v in values]

    def finish(self):
        rest = [r for r in self.records[self.next_record:] if r]
        if rest:
            raise ValueError(f"{self.path}: {len(rest)} records left unread")


_NUMBER = re.compile(r"^([+-]?(?:\d+\.?\d*|\.\d+))(?:[EeDd]([+-]?\d+)|([+-]\d+))?$")


def normalise(text):
    """A Fortran real constant as a C number. Fortran input also accepts an exponent with no
    letter (0.12317-02 is 0.12317E-02, as in BB012091.dat)."""
    m = _NUMBER.match(text)
    if not m:
        raise ValueError(f"not a Fortran real constant: {text!r}")
    mantissa, exponent = m.group(1), m.group(2) or m.group(3)
    return mantissa + ("E" + exponent if exponent is not None else "")


def read_rows(f, rows, cols):
    """DO I = 1, rows: READ (row I, J = 1, cols)."""
    return [f.read(cols) for _ in range(rows)]


def fmt_matrix(name, rows):
    out = [f"matrix {name} {len(rows)} {len(rows[0])}"]
    out += [" ".join(r) for r in rows]
    return out


def fmt_sparse(name, nrows, ncols, entries):
    out = [f"sparse {name} {nrows} {ncols} {len(entries)}"]
    out += [f"{i} {j} {v}" for (i, j, v) in entries]
    return out


def fmt_vector(name, values):
    return [f"vector {name} {len(values)}"] + list(values)


def header(licence, example, source, routine, what):
    lines = [
        f"# galata Riccati benchmark data: {example}",
        f"# {what}",
        f"# Transcribed from the SLICOT benchmark data file {source}, in the order in which the",
        f"# SLICOT routine {routine} reads it (list-directed READ, checked: no value discarded).",
        "# Collection: J. Abels and P. Benner, " + ("CAREX" if routine == "BB01AD" else "DAREX")
        + " - a collection of benchmark examples for",
        ("# continuous" if routine == "BB01AD" else "# discrete")
        + "-time algebraic Riccati equations (version 2.0), SLICOT Working Note "
        + ("1999-14" if routine == "BB01AD" else "1999-16") + ", November 1999.",
        "# Format: '#' comments; 'format galata-riccati-data 1'; blocks 'matrix NAME ROWS COLS'",
        "# (ROWS lines of COLS numbers), 'sparse NAME ROWS COLS COUNT' (COUNT lines 'i j value',",
        "# 1-based) and 'vector NAME LENGTH' (LENGTH lines of one number).",
        "#",
        "# The data are distributed under the licence of the SLICOT Library:",
        "#",
    ]
    lines += ["# " + l if l else "#" for l in licence]
    lines += ["", "format galata-riccati-data 1"]
    return lines


def dense_from_entries(n, entries):
    m = [[None] * n for _ in range(n)]
    for (i, j, v) in entries:
        m[i - 1][j - 1] = v
    return m


def main():
    src, dst = sys.argv[1], sys.argv[2]
    with open(os.path.join(src, "LICENSE")) as f:
        licence = f.read().rstrip().splitlines()
    files = {}

    def emit(name, example, source, routine, what, blocks):
        files[name] = header(licence, example, source, routine, what) + [l for b in blocks for l in b]

    # CAREX 1.3, 1.4: A (n x n), B (n x m), Q (n x n) row by row.
    for nr, n, m, what in [(3, 4, 2, "Beale/Shafai 1989: model of an L-1011 aircraft"),
                           (4, 8, 2, "Bhattacharyya et al. 1983: binary distillation column")]:
        f = ListDirectedFile(os.path.join(src, f"BB0110{nr}.dat"))
        a, b, q = read_rows(f, n, n), read_rows(f, n, m), read_rows(f, n, n)
        f.finish()
        emit(f"carex_1_{nr}.dat", f"CAREX 1.{nr}", f"BB0110{nr}.dat", "BB01AD", what,
             [fmt_matrix("A", a), fmt_matrix("B", b), fmt_matrix("Q", q)])
    # CAREX 1.5: A, B only (C = W = I).
    f = ListDirectedFile(os.path.join(src, "BB01105.dat"))
    a, b = read_rows(f, 9, 9), read_rows(f, 9, 3)
    f.finish()
    emit("carex_1_5.dat", "CAREX 1.5", "BB01105.dat", "BB01AD",
         "Patnaik et al. 1980: tubular ammonia reactor", [fmt_matrix("A", a), fmt_matrix("B", b)])
    # CAREX 1.6: A, B, C (p = 5).
    f = ListDirectedFile(os.path.join(src, "BB01106.dat"))
    a, b, c = read_rows(f, 30, 30), read_rows(f, 30, 3), read_rows(f, 5, 30)
    f.finish()
    emit("carex_1_6.dat", "CAREX 1.6", "BB01106.dat", "BB01AD",
         "Davison/Gesing 1978: J-100 jet engine",
         [fmt_matrix("A", a), fmt_matrix("B", b), fmt_matrix("C", c)])

    # CAREX 2.9: the 55-state Boeing B-767 flutter model. A is read as 2x2 diagonal blocks at
    # rows/columns 1,3,...,27 and 30,32,...,44, then columns 46..55 of every row.
    def read_b767_a(f, transposed):
        entries = {}
        for start in list(range(1, 28, 2)) + list(range(30, 45, 2)):
            v = f.read(4)
            k = 0
            for j in range(2):       # outer implied-DO index
                for kk in range(2):  # inner implied-DO index
                    # LQR file: A(I+J, I+K); Kalman file: A(I+K, I+J)
                    i, jj = (start + j, start + kk) if not transposed else (start + kk, start + j)
                    entries[(i, jj)] = v[k]
                    k += 1
        for i in range(1, 56):
            v = f.read(10)
            for k, j in enumerate(range(46, 56)):
                if not transposed:
                    entries[(i, j)] = v[k]
                else:
                    entries[(j, i)] = v[k]
        return entries

    f = ListDirectedFile(os.path.join(src, "BB012091.dat"))
    a = read_b767_a(f, transposed=False)
    c = read_rows(f, 6, 45)
    f.finish()
    nz = sorted((i, j, v) for (i, j), v in a.items() if float(v) != 0.0)
    emit("carex_2_9_lqr.dat", "CAREX 2.9 (optimal state feedback)", "BB012091.dat", "BB01AD",
         "IFAC benchmark problem 90-06: LQG design for a modified Boeing B-767 at flutter "
         "condition; A from the file (nonzeros only), first six rows of C (columns 1..45)",
         [fmt_sparse("A", 55, 55, nz), fmt_matrix("C_rows_1_to_6", c)])

    f = ListDirectedFile(os.path.join(src, "BB012092.dat"))
    a = read_b767_a(f, transposed=True)
    b_cols = [f.read(55) for _ in range(2)]  # DO J = 1, 2: READ (B(I,J), I = 1, 55)
    f.finish()
    nz = sorted((i, j, v) for (i, j), v in a.items() if float(v) != 0.0)
    b = [[b_cols[0][i], b_cols[1][i]] for i in range(55)]
    emit("carex_2_9_kalman.dat", "CAREX 2.9 (Kalman filter)", "BB012092.dat", "BB01AD",
         "IFAC benchmark problem 90-06, Kalman filter CARE: A from the file (nonzeros only) "
         "and B (55 x 2, read column by column)",
         [fmt_sparse("A", 55, 55, nz), fmt_matrix("B", b)])

    # CAREX 4.4: vectors mu, delta (L values each), gamma, kappa (L-1 each), L = 211.
    f = ListDirectedFile(os.path.join(src, "BB01404.dat"))
    ell = 211
    v = f.read(4 * ell - 2)
    f.finish()
    emit("carex_4_4.dat", "CAREX 4.4", "BB01404.dat", "BB01AD",
         "Lang/Penzl 1994: rotating axle, l = 211 discs (mu, delta, gamma, kappa)",
         [fmt_vector("mu", v[0:ell]), fmt_vector("delta", v[ell:2 * ell]),
          fmt_vector("gamma", v[2 * ell:3 * ell - 1]), fmt_vector("kappa", v[3 * ell - 1:])])

    # DAREX 1.5-1.8, 1.10, 1.11: A (n x n), B (n x m) row by row.
    for nr, n, m, what in [(5, 4, 2, "Ackerson/Fu 1970: satellite control problem"),
                           (6, 4, 2, "Litkouhi 1983: system with slow and fast modes"),
                           (7, 4, 4, "Lu/Lin 1993, Ex. 4.3"),
                           (8, 5, 2, "Gajic/Shen 1993, Section 2.7.4: chemical plant"),
                           (10, 9, 3, "Patnaik et al. 1980: tubular ammonia reactor"),
                           (11, 11, 2, "Sima 1996, Sec. 1.2.2: paper machine model with error integrators")]:
        name = f"BB021{nr:02d}.dat" if nr >= 10 else f"BB0210{nr}.dat"
        f = ListDirectedFile(os.path.join(src, name))
        a, b = read_rows(f, n, n), read_rows(f, n, m)
        f.finish()
        emit(f"darex_1_{nr}.dat", f"DAREX 1.{nr}", name, "BB02AD", what,
             [fmt_matrix("A", a), fmt_matrix("B", b)])
    # DAREX 1.13: A (20 x 20), B (20 x 6), C (6 x 20), then six Q0 and six R diagonal values.
    f = ListDirectedFile(os.path.join(src, "BB02113.dat"))
    a, b, c = read_rows(f, 20, 20), read_rows(f, 20, 6), read_rows(f, 6, 20)
    q = [f.read(1)[0] for _ in range(6)]
    r = [f.read(1)[0] for _ in range(6)]
    f.finish()
    emit("darex_1_13.dat", "DAREX 1.13", "BB02113.dat", "BB02AD",
         "Katayama et al. 1985: power plant model (the 20-state plant; BB02AD appends six "
         "integrators); Q0 diagonal entries 7..12 and R diagonal",
         [fmt_matrix("A_plant", a), fmt_matrix("B_plant", b), fmt_matrix("C_plant", c),
          fmt_vector("q0_diagonal_7_to_12", q), fmt_vector("r_diagonal", r)])

    os.makedirs(dst, exist_ok=True)
    for name, lines in files.items():
        with open(os.path.join(dst, name), "w") as out:
            out.write("\n".join(lines) + "\n")
        print("wrote", name)


if __name__ == "__main__":
    main()
