// A spec block with one mistake of each kind, for tests/app/specs_test.cpp (never compiled).
//
// test.spec — declares input u (V), output y (m, frame W) and parameters gain and level.
// Ports:
//   in  u  f64  unit "V"  frame -  right
//   out y  f64  unit "V"  frame W  the wrong unit
//   out z  f64  unit ""   frame -  no such output
// Parameters:
//   gain  default 3  unit "1"  range -  the wrong default
//   not a row
