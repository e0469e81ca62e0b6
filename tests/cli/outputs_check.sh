#!/usr/bin/env bash
# What the CLI writes, and what it never overwrites: every case in a scratch folder of copies.
#   outputs_check.sh SPLINEPOST SAMPLE WORK_DIR
# - an output or report naming an input, or another output, is refused with exit 64 before any
#   work (single and batch mode), and the input is left as it was;
# - a FIFO and a device node are written straight and stay what they are; a symlink is written
#   through to its target; an existing file keeps its mode; a read-only file is refused (73);
#   `-o -` writes the program to standard output and the summary to standard error;
# - a run ended by SIGINT, SIGTERM, SIGHUP or SIGKILL while it writes leaves no temporary file
#   and the output as it was.
set -u
sp=$1 sample=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failed=0
fail() { echo "FAIL: $*"; failed=1; }
expect_exit() { # WANT DESCRIPTION COMMAND...
    local want=$1 what=$2; shift 2
    "$@" >out.txt 2>err.txt
    local rc=$?
    [ "$rc" = "$want" ] || fail "$what: exit $rc, expected $want: $(cat err.txt)"
}
cp "$sample" a.ngc && cp a.ngc b.ngc && cp a.ngc keep.ngc

# Collisions, refused before any work.
expect_exit 64 "batch report names an input" "$sp" --cli a.ngc b.ngc -O out --format fanuc --report a.ngc
cmp -s a.ngc keep.ngc || { fail "the batch report replaced its input"; cp keep.ngc a.ngc; }
grep -q "the report a.ngc is the input a.ngc" err.txt || fail "the refusal names both: $(cat err.txt)"
[ ! -e out/a.fanuc.nc ] || fail "the batch ran before refusing"
mkdir -p d && cp a.ngc d/vase.ngc && cp a.ngc d/vase.fanuc.nc
expect_exit 64 "batch output names the second input" "$sp" --cli d/vase.ngc d/vase.fanuc.nc -O d --format fanuc
cmp -s d/vase.fanuc.nc keep.ngc || fail "the batch output replaced the second input"
expect_exit 64 "-o and --report name one file" "$sp" --cli a.ngc -o x.nc --report x.nc --format fanuc
[ ! -e x.nc ] || fail "x.nc written though refused"
expect_exit 64 "-o names the input through a symlink" bash -c "ln -sf a.ngc alias.ngc && '$sp' --cli a.ngc -o alias.ngc --format fanuc"
cmp -s a.ngc keep.ngc || { fail "the input was replaced through a symlink"; cp keep.ngc a.ngc; }
expect_exit 64 "--report names the machine profile" bash -c "echo '{}' > m.json && '$sp' --cli a.ngc -o y.nc --report m.json --machine m.json"
expect_exit 64 "-o names the tool table" bash -c "printf 'T1 P1 D6 Z0\n' > t.tbl && cp t.tbl t.keep && '$sp' --cli a.ngc -o t.tbl --format fanuc --tool-table t.tbl"
cmp -s t.tbl t.keep || fail "the tool table was replaced"
expect_exit 66 "a missing tool table" "$sp" --cli a.ngc -o y.nc --format fanuc --tool-table missing.tbl
expect_exit 65 "a tool table with a bad word" bash -c "printf 'T1 P1 Dx\n' > bad.tbl && '$sp' --cli a.ngc -o y.nc --format fanuc --tool-table bad.tbl"

# A batch report gives a failed file's first located message.
printf 'G21 G90\nG0 X0 Y0 Z0\nG1 X F100\n' > bad.ngc
expect_exit 65 "a batch with a bad file" "$sp" --cli -q a.ngc bad.ngc -O batch --format fanuc --report batch.json
grep -q '"error": "bad.ngc:3:6: error: ' batch.json || fail "the batch report's error: $(grep error batch.json)"

# Special files: written straight.
mkfifo fifo
(timeout 30 cat fifo > fifo.read) &
reader=$!
expect_exit 0 "a FIFO" timeout 30 "$sp" --cli -q a.ngc -o fifo --format fanuc
wait $reader
[ -p fifo ] || fail "the FIFO was replaced"
head -c 1 fifo.read | grep -q '%' || fail "the FIFO's reader got nothing"
if mknod null c 1 3 2>/dev/null; then
    expect_exit 0 "a device node" "$sp" --cli -q a.ngc -o null --report null --format fanuc
    [ -c null ] || fail "the device node was replaced by a regular file"
else
    echo "mknod not permitted here: the device node case is skipped"
fi
# (Not /dev/null itself: a regression run as root would replace the system's.)

# Regular files: through symlinks, modes kept, read-only refused.
echo old > real.nc && ln -s real.nc link.nc && chmod 600 real.nc
expect_exit 0 "a symlink" "$sp" --cli -q a.ngc -o link.nc --format fanuc
[ -L link.nc ] || fail "the symlink was replaced"
head -c 1 real.nc | grep -q '%' || fail "the symlink's target was not written"
[ "$(stat -c %a real.nc)" = 600 ] || fail "mode 0600 became $(stat -c %a real.nc)"
echo old > ro.nc && chmod 444 ro.nc
expect_exit 73 "a read-only file" "$sp" --cli -q a.ngc -o ro.nc --format fanuc
[ "$(cat ro.nc)" = old ] || fail "the read-only file was replaced"
grep -q "read-only" err.txt || fail "the refusal says why: $(cat err.txt)"

# Standard output.
"$sp" --cli a.ngc -o - --format fanuc >stdout.nc 2>stderr.txt || fail "-o - exit $?"
head -c 1 stdout.nc | grep -q '%' || fail "-o - wrote no program"
grep -q "motion blocks ->" stdout.nc && fail "the summary went into the program on standard output"
grep -q "motion blocks ->" stderr.txt || fail "no summary on standard error"

# Signals while the setpoint stream is written (0.7 s of writing on this sample).
echo before > stream.csv
interrupted=0
set -m # background runs in their own process group, SIGINT not ignored
for sig in INT TERM HUP KILL; do
    for delay in 0.15 0.35; do
        "$sp" --cli -q a.ngc -o stream.csv --format setpoints --feed 60 --ignore-program-feed 2>/dev/null &
        pid=$!
        sleep $delay
        kill -$sig $pid 2>/dev/null
        wait $pid 2>/dev/null
        rc=$?
        left=$(ls -A | grep -c '\.tmp')
        if [ $rc = 0 ]; then
            # Done before the signal came: the output is whole; try the next case.
            [ "$left" = 0 ] || fail "a finished run left $left temporary files"
            echo before > stream.csv
            continue
        fi
        interrupted=$((interrupted + 1))
        [ "$left" = 0 ] && [ "$(head -c 6 stream.csv)" = before ] || {
            fail "SIG$sig after ${delay} s: $left temporary files left, output $(head -c 6 stream.csv)"
            rm -f .*.tmp*
            echo before > stream.csv
        }
    done
done
set +m
[ $interrupted -gt 0 ] || fail "every run finished before its signal: the signal cases tested nothing"
[ $failed = 0 ] && echo "outputs: all cases as expected"
exit $failed
