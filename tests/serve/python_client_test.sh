#!/usr/bin/env bash
# examples/clients/client.py against a running coverbal serve: it sends examples/hello_bml.xml, prints the
# feedback as it arrives and exits 0 once the block has ended.
# tests/serve/python_client_test.sh COVERBAL SOURCE_DIR
set -euo pipefail
coverbal=$1 source=$2
out=$(mktemp -d)
trap 'kill "$server" 2>/dev/null || true; rm -rf "$out"' EXIT
"$coverbal" serve --port 0 --for 60 > "$out/serve.txt" &
server=$!
for _ in $(seq 100); do grep -q '^listening on ' "$out/serve.txt" && break; sleep 0.1; done
url=$(sed -n 's|^listening on http://\(.*\)$|ws://\1/bml|p' "$out/serve.txt")
[ -n "$url" ] || { echo "coverbal serve printed no address"; exit 1; }
/usr/bin/python3 "$source/examples/clients/client.py" --url "$url" "$source/examples/hello_bml.xml" > "$out/client.txt"
cat "$out/client.txt"
grep -q '<blockProgress id="[^"]*:start"' "$out/client.txt"
grep -q '<syncPointProgress id="[^"]*:end"' "$out/client.txt"
grep -q '<blockProgress id="[^"]*:end"' "$out/client.txt"
! grep -q '<warningFeedback' "$out/client.txt"
# SIGINT stops the server: exit 0.
kill -INT "$server"
wait "$server"
echo "coverbal serve exited with $? after SIGINT"
# A server that is not there: a clear error and exit 3.
set +e
/usr/bin/python3 "$source/examples/clients/client.py" --url ws://127.0.0.1:1/bml "$source/examples/hello_bml.xml" 2> "$out/err.txt"
status=$?
set -e
[ "$status" = 3 ] && grep -q 'client.py: error:' "$out/err.txt"
