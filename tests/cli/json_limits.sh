#!/usr/bin/env bash
# JSON files past the reader's limits (64 levels, 8,000,000 values) are
# refused with the limit's message and exit status 1, in memory bounded by
# `ulimit -v` (400 MB for a 60 MiB file) and in seconds: sniffing the file's
# kind stops early, and the limits are checked before any tree is built.
# The files are generated in the build folder, never in the source tree.
#   json_limits.sh MOTE FOLDER
set -u
mote=$1
folder=$2
mkdir -p "$folder"
deep=$folder/deep.emitter.json
many=$folder/many.emitter.json
trap 'rm -f "$deep" "$many"' EXIT
bytes=$((60 * 1024 * 1024))

# No "format" at all: the name says emitter, the loader says why not.
head -c "$bytes" /dev/zero | tr '\0' '[' >"$deep"
# "version" only at the end: a sniffer that reads on for it must stop at the limit.
{
    printf '{"format": "mote.emitter", "values": ['
    yes '0,' | tr -d '\n' | head -c "$bytes"
    printf '0], "version": 1}'
} >"$many"

failed=0
expect() {  # expect FILE MESSAGE COMMAND...: exit status 1, MESSAGE on stderr
    local file=$1 message=$2
    shift 2
    local err status
    err=$( (ulimit -v 400000 && timeout 60 "$mote" "$@" "$file") 2>&1 >/dev/null)
    status=$?
    if [[ $status -ne 1 || $err != *"$message"* ]]; then
        echo "FAILED: mote $* $file: exit status $status, expected 1 and '$message'; stderr:"
        echo "$err" | head -c 2000
        echo
        failed=1
    else
        echo "ok: mote $* $(basename "$file"): $message"
    fi
}
expect "$deep" "deep.emitter.json:1:65: nested deeper than 64 levels" validate
expect "$deep" "nested deeper than 64 levels" info
expect "$many" "too many values: the limit is 8000000" validate
expect "$many" "too many values: the limit is 8000000" info
exit $failed
