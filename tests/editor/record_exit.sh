#!/bin/sh
# Runs a command and writes its exit status into the file named first.
# xvfb-run returns 5 instead of the command's status when its own clean-up
# races the X server's exit ("problem while cleaning up temporary
# directory"), so the smoke tests read the status from here.
status_file=$1
shift
"$@"
status=$?
echo "$status" > "$status_file"
exit "$status"
