#!/usr/bin/env bash
# compare_csv.sh BASELINE ACTUAL KEYCOLS REL
# Compares two CSV files row by row (same order, same header). Columns listed in KEYCOLS
# (comma-separated 1-based indices) must match as text; every other numeric column must agree
# within REL relative to the value or REL times the largest magnitude of that column in the
# baseline (the absolute floor scaled to the channel's size). Prints every mismatch.
set -u
base=$1 actual=$2 keys=$3 rel=$4
awk -F, -v keys="$keys" -v rel="$rel" -v bname="$base" '
  BEGIN { n = split(keys, k, ","); for (i = 1; i <= n; i++) iskey[k[i]] = 1 }
  FNR == NR { b[FNR] = $0; nb = FNR
              if (FNR > 1) for (c = 1; c <= NF; c++) if ($c + 0 == $c) { v = ($c < 0 ? -$c : $c); if (v > colmax[c]) colmax[c] = v }
              next }
  { if (FNR > nb) { print "extra row " FNR ": " $0; bad = 1; next }
    nbf = split(b[FNR], bf, ",")
    if (nbf != NF) { print "row " FNR ": " NF " columns, baseline " nbf; bad = 1; next }
    for (c = 1; c <= NF; c++) {
      if (FNR == 1 || iskey[c] || bf[c] == $c) { if (bf[c] != $c) { print "row " FNR " col " c ": \"" $c "\" expected \"" bf[c] "\""; bad = 1 }; continue }
      if ((bf[c] + 0 != bf[c]) || ($c + 0 != $c)) { print "row " FNR " col " c ": \"" $c "\" expected \"" bf[c] "\""; bad = 1; continue }
      d = $c - bf[c]; if (d < 0) d = -d
      s = (bf[c] < 0 ? -bf[c] : bf[c])
      tol = rel * (s > rel * colmax[c] ? s : colmax[c])
      if (d > tol) { printf "row %d col %d: %s expected %s (|diff| %.3g > tol %.3g)\n", FNR, c, $c, bf[c], d, tol; bad = 1 }
    }
  }
  END { if (FNR < nb) { print "missing rows: " nb - FNR; bad = 1 }; exit bad }
' "$base" "$actual"
