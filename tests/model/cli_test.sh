#!/bin/sh
# cli_test.sh — `sds920 model sweep` from the command line, as CTest runs it:
#   cli_test.sh SDS920 WORKDIR CASE
# bad-param: an unknown --param name: its message and exit status 1.
# bad-range: a range outside the parameter's domain: its message and exit status 1.
# emulated:  one grid point also on the emulated 920 (reproduce odp with the point's deck,
#            3 cycles): the typed RPM equals the native model's, and the CSV has the row.
sds920=$1
dir=$2
mkdir -p "$dir"
case $3 in
  bad-param)
    out=$("$sds920" model sweep --param FOO=1:2:3 --csv "$dir/bad.csv" 2>&1); st=$?
    echo "$out"
    test $st -eq 1 && echo "$out" | grep -q 'unknown parameter FOO' ;;
  bad-range)
    out=$("$sds920" model sweep --param W=-1:2:3 --csv "$dir/bad.csv" 2>&1); st=$?
    echo "$out"
    test $st -eq 1 && echo "$out" | grep -q 'W must be greater than 0' ;;
  emulated)
    out=$("$sds920" model sweep --param F1=72:72:1 --emulated 1 --emulated-cycles 3 --quiet --csv "$dir/s.csv" 2>&1); st=$?
    echo "$out"
    cat "$dir/s-emulated.csv"
    test $st -eq 0 && echo "$out" | grep -q 'same cycle: RPM (typed) 0,' && grep -q '^72,1,ok,3,' "$dir/s-emulated.csv" ;;
  *) echo "unknown case $3"; exit 2 ;;
esac
