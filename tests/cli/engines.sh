# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by the tests that start daemons (shard_ssh.sh, shard_slurm.sh).

# free_ports N: N distinct TCP ports free on 127.0.0.1 now, one per line (all bound at once, so
# none repeats)
free_ports() {
  python3 -c 'import socket, sys
socks = [socket.socket() for _ in range(int(sys.argv[1]))]
for s in socks: s.bind(("127.0.0.1", 0))
for s in socks: print(s.getsockname()[1])' "$1"
}

# path_without_flatride: $PATH less every folder that holds a flatride, so a test shows that
# its commands reach the binary by the path they were given
path_without_flatride() {
  printf '%s\n' "$PATH" | tr ':' '\n' | while IFS= read -r dir; do
    [ -n "$dir" ] && [ ! -e "$dir/flatride" ] && printf '%s\n' "$dir"
  done | paste -sd: -
}
