// binary_test.cpp — placeholder filled below
