// run_test.cpp — placeholder filled below
