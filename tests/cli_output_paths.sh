#!/usr/bin/env bash
# Output and input paths that are not plain files: standard output, devices, FIFOs, symlinks,
# sets of outputs that must be written all or not at all, and inputs without an end.
# Usage: cli_output_paths.sh SLASIM SOURCE_DIR
# Device nodes are made by the test in its own folder (mknod, as root); the machine's own /dev
# nodes are never touched.
set -u

# Absolute paths: some cases run from inside the test folder.
case $1 in /*) SLASIM=$1 ;; *) SLASIM=$PWD/$1 ;; esac
case $2 in /*) SOURCE=$2 ;; *) SOURCE=$PWD/$2 ;; esac
EXAMPLE="$SOURCE/examples/fsae_baseline.json"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# Runs slasim with a time limit; sets rc, and leaves stdout and stderr in $dir/out and $dir/err.
run() {
  timeout 20 "$SLASIM" "$@" >"$dir/out" 2>"$dir/err"
  rc=$?
}

# Fails unless $dir holds no temporary files (".NAME.XXXXXX") left by an output.
check_no_temporaries() {
  local what=$1 stray
  stray=$(find "$dir" -name '.*.??????' -print)
  [ -z "$stray" ] || fail "$what: temporaries left behind: $stray"
}

# Strict check: all of standard output is one JSON document.
check_stdout_is_pure_json() {
  python3 -c 'import json,sys; json.load(sys.stdin)' <"$dir/out" || fail "--json -: stdout is not pure JSON"
}

can_mknod=yes
if [ "$(id -u)" != 0 ]; then
  echo "SKIP: device cases need root (mknod)"
  can_mknod=no
fi

# --- --json - : the document goes to standard output -------------------------------------
run analyze "$EXAMPLE" --json -
[ "$rc" = 0 ] || fail "--json -: exit $rc: $(cat "$dir/err")"
grep -q '"cornering_roll_center"' "$dir/out" || fail "--json -: no JSON document on stdout"
# While the console summary still shares stdout, only the JSON's presence is checked; once the
# summary goes to stderr, stdout must parse as JSON on its own.
if [ "$(head -c 1 "$dir/out")" = "{" ] && ! grep -q -e 'caster angle' -e '^wrote ' "$dir/out"; then
  check_stdout_is_pure_json
fi
run analyze "$EXAMPLE" --json - --csv -
[ "$rc" = 2 ] && grep -q 'given for two outputs' "$dir/err" || fail "--json - --csv -: exit $rc: $(cat "$dir/err")"

# --- a character device: written in place, never replaced ----------------------------------
if [ "$can_mknod" = yes ]; then
  if mknod "$dir/nulldev" c 1 3; then
    run analyze "$EXAMPLE" --json "$dir/nulldev"
    [ "$rc" = 0 ] || fail "--json nulldev: exit $rc: $(cat "$dir/err")"
    [ -c "$dir/nulldev" ] || fail "--json nulldev: no longer a character device"
    ls -A "$dir" | grep -q '^\.nulldev\.' && fail "--json nulldev: temporary left beside the device"
  else
    fail "mknod $dir/nulldev c 1 3 failed"
  fi
  # A full device: the write fails after the files are in place, and the error says why.
  if mknod "$dir/full" c 1 7; then
    run analyze "$EXAMPLE" --json "$dir/full"
    [ "$rc" = 2 ] && grep -q 'No space left' "$dir/err" || fail "--json full: exit $rc: $(cat "$dir/err")"
    [ -c "$dir/full" ] || fail "--json full: no longer a character device"
  else
    fail "mknod $dir/full c 1 7 failed"
  fi
fi

# --- a FIFO: its reader gets the document, the FIFO stays a FIFO ---------------------------
mkfifo "$dir/fifo"
timeout 20 cat "$dir/fifo" >"$dir/fifo.out" &
reader=$!
run analyze "$EXAMPLE" --json "$dir/fifo"
[ "$rc" = 0 ] || fail "--json fifo: exit $rc: $(cat "$dir/err")"
wait "$reader" || fail "--json fifo: the reader failed or timed out"
grep -q '"cornering_roll_center"' "$dir/fifo.out" || fail "--json fifo: the reader did not get the JSON"
[ -p "$dir/fifo" ] || fail "--json fifo: no longer a FIFO"
check_no_temporaries "--json fifo"

# --- a symlink to a regular file: the target is replaced, the link stays --------------------
mkdir "$dir/real"
echo old >"$dir/real/target.json"
chmod 600 "$dir/real/target.json"
ln -s real/target.json "$dir/link.json"
(cd "$dir" && timeout 20 "$SLASIM" analyze "$EXAMPLE" --json link.json >"$dir/out" 2>"$dir/err")
rc=$?
[ "$rc" = 0 ] || fail "--json link.json: exit $rc: $(cat "$dir/err")"
[ -L "$dir/link.json" ] || fail "--json link.json: no longer a symlink"
grep -q '"cornering_roll_center"' "$dir/real/target.json" || fail "--json link.json: the target does not hold the JSON"
[ "$(stat -c %a "$dir/real/target.json")" = 600 ] || fail "--json link.json: the target lost its mode 600"
check_no_temporaries "--json link.json"

# A dangling symlink: the file it points to is created.
ln -s real/new.json "$dir/dangling.json"
run analyze "$EXAMPLE" --json "$dir/dangling.json"
[ "$rc" = 0 ] || fail "--json dangling.json: exit $rc: $(cat "$dir/err")"
[ -L "$dir/dangling.json" ] || fail "--json dangling.json: no longer a symlink"
grep -qs '"cornering_roll_center"' "$dir/real/new.json" || fail "--json dangling.json: real/new.json not written"
[ "$(stat -c %a "$dir/real/new.json" 2>/dev/null)" = 644 ] || fail "--json dangling.json: new file not 0644"
# ... unless where it points has no directory.
ln -s nowhere/x.json "$dir/nowhere.json"
run analyze "$EXAMPLE" --json "$dir/nowhere.json"
[ "$rc" = 2 ] && grep -q 'nowhere.json' "$dir/err" || fail "--json nowhere.json: exit $rc: $(cat "$dir/err")"

# --- a set of outputs: all or nothing -------------------------------------------------------
run analyze "$EXAMPLE" --json "$dir/ok.json" --csv "$dir/nodir/x.csv"
[ "$rc" = 2 ] || fail "--json ok.json --csv nodir/x.csv: exit $rc (expected 2)"
grep -q 'nodir/x.csv' "$dir/err" || fail "--json ok.json --csv nodir/x.csv: error does not name the path: $(cat "$dir/err")"
[ -e "$dir/ok.json" ] && fail "--json ok.json --csv nodir/x.csv: ok.json was written"
check_no_temporaries "--json ok.json --csv nodir/x.csv"

run analyze "$EXAMPLE" --json "$dir/a.json" --csv "$dir/./a.json"
[ "$rc" = 2 ] && grep -q 'given for two outputs' "$dir/err" || fail "--json a.json --csv ./a.json: exit $rc: $(cat "$dir/err")"
[ -e "$dir/a.json" ] && fail "--json a.json --csv ./a.json: a.json was written"
(cd "$dir" && timeout 20 "$SLASIM" analyze "$EXAMPLE" --json a.json --csv ./a.json >"$dir/out" 2>"$dir/err")
rc=$?
[ "$rc" = 2 ] && [ ! -e "$dir/a.json" ] || fail "--json a.json --csv ./a.json (relative): exit $rc, or a.json written"
run analyze "$EXAMPLE" --json "$dir/a.json" --csv "$dir/real/../a.json"
[ "$rc" = 2 ] || fail "--json a.json --csv real/../a.json: exit $rc (expected 2)"
run analyze "$EXAMPLE" --json "$dir/real/target.json" --csv "$dir/link.json"
[ "$rc" = 2 ] || fail "--json real/target.json --csv link.json (the same file): exit $rc (expected 2)"
run analyze "$EXAMPLE" --json "$dir/real"
[ "$rc" = 2 ] && grep -q 'is a directory' "$dir/err" || fail "--json real (a directory): exit $rc: $(cat "$dir/err")"
check_no_temporaries "duplicate outputs"

run analyze "$EXAMPLE" --json "$dir/b.json" --csv "$dir/b.csv"
[ "$rc" = 0 ] && [ -s "$dir/b.json" ] && [ -s "$dir/b.csv" ] || fail "--json b.json --csv b.csv: exit $rc: $(cat "$dir/err")"
[ "$(stat -c %a "$dir/b.json" 2>/dev/null)" = 644 ] || fail "--json b.json: new file not 0644"

# --- the console summary on a device that refuses it: exit 2, not 0 with nothing written ---
TARGETS="$SOURCE/targets/fsae_improved.json"
if [ "$can_mknod" = yes ] && [ -c "$dir/full" ]; then
  for command in "analyze $EXAMPLE" "sensitivity $EXAMPLE" "compare $EXAMPLE $EXAMPLE" \
                 "scan $EXAMPLE --point lower_outer --axis y --from 4 --to 6" "tolerance $EXAMPLE --tolerance 0.01 --samples 50"; do
    # shellcheck disable=SC2086  # the words of the command
    timeout 60 "$SLASIM" $command >"$dir/full" 2>"$dir/err"
    rc=$?
    [ "$rc" = 2 ] && grep -q 'cannot write the console output: No space left' "$dir/err" || fail "$command > full: exit $rc: $(cat "$dir/err")"
  done
  timeout 20 "$SLASIM" analyze "$EXAMPLE" --json - >"$dir/out" 2>"$dir/full"
  rc=$?
  [ "$rc" = 2 ] || fail "analyze --json - 2> full (the summary on stderr): exit $rc"
fi

# --- an empty output path is refused, not taken for "not given" ----------------------------
for command in "analyze $EXAMPLE --json" "analyze $EXAMPLE --csv" "analyze $EXAMPLE --steer-csv" "analyze $EXAMPLE --roll-csv" \
               "analyze $EXAMPLE --report" "sensitivity $EXAMPLE --json" "sensitivity $EXAMPLE --csv" "sensitivity $EXAMPLE --report" \
               "tolerance $EXAMPLE --tolerance 0.01 --json" "tolerance $EXAMPLE --tolerance 0.01 --report" \
               "scan $EXAMPLE --point lower_outer --axis y --from 4 --to 6 --csv" \
               "scan $EXAMPLE --point lower_outer --axis y --from 4 --to 6 --json" \
               "scan $EXAMPLE --point lower_outer --axis y --from 4 --to 6 --report" "compare $EXAMPLE $EXAMPLE --json" \
               "compare $EXAMPLE $EXAMPLE --csv" "compare $EXAMPLE $EXAMPLE --report" "optimize $EXAMPLE $TARGETS --out" \
               "optimize $EXAMPLE $TARGETS --out $dir/o.json --json" "optimize $EXAMPLE $TARGETS --out $dir/o.json --report" \
               "optimize $EXAMPLE $TARGETS --pareto 0,1 --csv"; do
  # shellcheck disable=SC2086
  run $command ""
  [ "$rc" = 2 ] && [ "$(wc -l <"$dir/err")" = 1 ] && grep -q -- '-[a-z-]*: is empty: give a file' "$dir/err" \
    || fail "$command \"\": exit $rc: $(cat "$dir/err")"
done
[ -e "$dir/o.json" ] && fail "optimize --out o.json with an empty --json: o.json was written"

# --- outputs are checked before the work: a directory that refuses new files (here /proc) ---
# A search of 10^7 samples or evaluations would outlast the time limit; the error comes first.
run tolerance "$EXAMPLE" --tolerance 0.01 --samples 10000000 --json /proc/slasim-test.json
[ "$rc" = 2 ] && grep -q '/proc/slasim-test.json: cannot write' "$dir/err" && ! grep -q 'samples' "$dir/err" \
  || fail "tolerance --json /proc/...: exit $rc: $(cat "$dir/err")"
run optimize "$EXAMPLE" "$TARGETS" --max-evals 10000000 --out /proc/slasim-test.json
[ "$rc" = 2 ] && grep -q '/proc/slasim-test.json: cannot write' "$dir/err" || fail "optimize --out /proc/...: exit $rc: $(cat "$dir/err")"
for command in "analyze $EXAMPLE --report" "sensitivity $EXAMPLE --csv" "compare $EXAMPLE $EXAMPLE --json" \
               "scan $EXAMPLE --point lower_outer --axis y --from 4 --to 6 --json"; do
  # shellcheck disable=SC2086
  run $command /proc/slasim-test.out
  [ "$rc" = 2 ] && grep -q '/proc/slasim-test.out: cannot write' "$dir/err" || fail "$command /proc/...: exit $rc: $(cat "$dir/err")"
done
check_no_temporaries "outputs checked before the work"

# --- a signal while the outputs are written: no temporary left beside them -----------------
# The FIFO holds the write between the temporary of a.json and its rename: opening it waits for
# a reader that never comes. Job control (set -m) so that the background job takes SIGINT. The
# temporary waited for is the one holding the JSON (-size +0): the empty one that the check of
# the outputs makes and removes before the analysis (fsync'd, so it can stay long enough on a
# busy disk for a poll to see it) is gone when the signal comes.
mkfifo "$dir/stuck"
for sig in TERM INT; do
  (
    set -m
    "$SLASIM" analyze "$EXAMPLE" --json "$dir/a.json" --csv "$dir/stuck" >/dev/null 2>&1 &
    pid=$!
    for _ in $(seq 100); do
      [ -n "$(find "$dir" -maxdepth 1 -name '.a.json.??????' -size +0)" ] && break
      sleep 0.1
    done
    [ -n "$(find "$dir" -maxdepth 1 -name '.a.json.??????' -size +0)" ] || echo "no temporary appeared" >"$dir/signal.err"
    kill -"$sig" "$pid"
    wait "$pid"
    echo "$?" >"$dir/signal.rc"
  ) 2>/dev/null  # the shell's job notice
  [ -e "$dir/signal.err" ] && fail "SIG$sig: $(cat "$dir/signal.err")"
  rm -f "$dir/signal.err"
  expected=$((128 + $(kill -l "$sig")))
  [ "$(cat "$dir/signal.rc")" = "$expected" ] || fail "SIG$sig while writing: exit $(cat "$dir/signal.rc"), expected $expected (death by the signal)"
  [ -e "$dir/a.json" ] && fail "SIG$sig while writing: a.json was written"
  check_no_temporaries "SIG$sig while writing"
done
rm -f "$dir/stuck"

# --- inputs that never end, or are too large ----------------------------------------------
# Exit 2 (not 124 from timeout) with one line on stderr naming the limit.
check_too_large() {
  local what=$1
  run analyze "$2"
  [ "$rc" = 2 ] || fail "$what: exit $rc (expected 2)"
  [ "$(wc -l <"$dir/err")" = 1 ] && grep -q 'larger than 16 MiB' "$dir/err" || fail "$what: stderr: $(head -c 300 "$dir/err")"
}
if [ "$can_mknod" = yes ]; then
  if mknod "$dir/zero" c 1 5 && mknod "$dir/urandom" c 1 9; then
    check_too_large "design from a zero device" "$dir/zero"
    check_too_large "design from a urandom device" "$dir/urandom"
  else
    fail "mknod $dir/zero c 1 5 or $dir/urandom c 1 9 failed"
  fi
fi
python3 -c 'import sys; sys.stdout.write(" " * (17 * 1024 * 1024))' >"$dir/spaces.json"
check_too_large "a 17 MiB design of spaces" "$dir/spaces.json"
rm -f "$dir/spaces.json"
run analyze "$dir/real"
[ "$rc" = 2 ] && grep -q 'is a directory' "$dir/err" || fail "design is a directory: exit $rc: $(cat "$dir/err")"

if [ "$failures" != 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all output path checks passed"
