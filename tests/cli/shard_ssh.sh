#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's "GNU Parallel over ssh" example, as written (a small grid and shard count put in),
# against an sshd this test starts on 127.0.0.1 with its own host and client keys: the merged
# study must be the unsharded bytes.
#
# Nothing outside the test's folder is touched. The client reads only the test's ssh config
# (ssh -F: its key, its known_hosts), HOME is a folder of the test's, and sshd runs
# in a mount namespace of its own where /root (the remote home) is a folder of the test and /run
# a fresh tmpfs (for the privilege-separation folder /run/sshd). sshd is stopped by its PID on exit.
# Exit 77 (skipped) without root, sshd, rsync, GNU Parallel or mount namespaces.
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
readme=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/engines.sh"
skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root (sshd, and a mount namespace for the remote home)"
for tool in /usr/sbin/sshd ssh ssh-keygen rsync parallel unshare python3; do
  command -v "$tool" >/dev/null 2>&1 ||
    skip "$tool is missing (Debian packages openssh-server, openssh-client, rsync, parallel)"
done
unshare -m true 2>/dev/null || skip "no mount namespaces here (unshare -m)"

work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-ssh.XXXXXX")
sshd_pid=
stop() {
  [ -n "$sshd_pid" ] && kill "$sshd_pid" 2>/dev/null && wait "$sshd_pid" 2>/dev/null
  rm -rf "$work"
}
trap stop EXIT
trap 'exit 1' HUP INT TERM
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
fatal() { echo "FAIL: $*"; [ -f "$work/sshd.log" ] && sed 's/^/sshd: /' "$work/sshd.log"; exit 1; }

# the README's block, the grid and the shard count made small
readme_grid='front.ride_rate=10..60kN/m:400 quarter.damping_ratio=0.1..0.6:400'
small_grid='front.ride_rate=10..60kN/m:6 quarter.damping_ratio=0.1..0.6:4'
sh "$here/readme_block.sh" "$readme" parallel-ssh > "$work/readme.sh" || exit 1
grep -qF "$readme_grid" "$work/readme.sh" || fatal "the README's ssh example no longer sweeps $readme_grid"
grep -q '^n=16$' "$work/readme.sh" || fatal "the README's ssh example no longer sets n=16"
sed -e "s|$readme_grid|$small_grid|" -e 's|^n=16$|n=5|' "$work/readme.sh" > "$work/example.sh"
metric=$(sed -n 's/.*--metric \([^ ]*\).*/\1/p' "$work/example.sh")
[ -n "$metric" ] || fatal "no --metric in the README's ssh example"

port=$(free_ports 1)
cd "$work" || exit 1
mkdir home remote-home
export HOME="$work/home"   # parallel's cache (~/.parallel) and the renderer's (~/.cache)
ssh-keygen -q -t ed25519 -N '' -C flatride-test-host -f host_key || fatal "ssh-keygen (host key)"
ssh-keygen -q -t ed25519 -N '' -C flatride-test-client -f client_key || fatal "ssh-keygen (client key)"
cp client_key.pub authorized_keys
printf 'flatride-test-sshd %s\n' "$(cut -d' ' -f1,2 host_key.pub)" > known_hosts
cat > sshd_config <<EOF
ListenAddress 127.0.0.1
Port $port
HostKey $work/host_key
AuthorizedKeysFile $work/authorized_keys
PidFile $work/sshd.pid
PermitRootLogin prohibit-password
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
StrictModes no
UseDNS no
PrintMotd no
PrintLastLog no
MaxStartups 100
MaxSessions 100
SetEnv PATH="$(path_without_flatride)"
EOF
# host1 and host2 of the README: two logins on the one sshd
cat > ssh_config <<EOF
Host host1 host2
  HostName 127.0.0.1
  Port $port
  User $(id -un)
  IdentityFile $work/client_key
  IdentitiesOnly yes
  IdentityAgent none
  UserKnownHostsFile $work/known_hosts
  GlobalKnownHostsFile /dev/null
  HostKeyAlias flatride-test-sshd
  StrictHostKeyChecking yes
  UpdateHostKeys no
  BatchMode yes
  LogLevel ERROR
EOF
# unshare without --fork execs: the PID is sshd's
unshare -m sh -c "mount -t tmpfs tmpfs /run && mkdir /run/sshd &&
  mount --bind '$work/remote-home' /root && exec /usr/sbin/sshd -D -e -f '$work/sshd_config'" \
  > sshd.log 2>&1 &
sshd_pid=$!
unset PARALLEL PARALLEL_SSHLOGIN   # the user's own defaults for parallel do not apply
export PARALLEL_SSH="ssh -F $work/ssh_config"
tries=0
until $PARALLEL_SSH host1 true 2>/dev/null; do
  tries=$((tries + 1))
  kill -0 "$sshd_pid" 2>/dev/null || { sshd_pid=; fatal "sshd did not start"; }
  [ "$tries" -lt 50 ] || fatal "sshd does not answer on 127.0.0.1:$port"
  sleep 0.1
done
# the remote login's PATH (sshd's SetEnv) reaches no flatride: the README gives the absolute path
$PARALLEL_SSH host1 'command -v flatride' >/dev/null 2>&1 && fatal "flatride is on the remote PATH: the test proves nothing"

"$bin" vehicle show jaguar > home/car.ini || fatal "vehicle show jaguar"
# shellcheck disable=SC2086 # the grid is two words
(cd home && "$bin" sweep $small_grid --metric "$metric" -v car.ini -o whole.csv) || fatal "unsharded sweep"
if ! (cd home && PATH="$(dirname "$bin"):$PATH" sh -e "$work/example.sh") \
    > example.out 2>&1; then
  sed 's/^/example: /' example.out
  bad "the README's ssh example failed"
fi
cmp -s home/whole.csv home/quarter-map/study.csv || bad "the merged study differs from the unsharded sweep"
[ "$(find home/quarter-map -name 'part*.csv' | wc -l)" -eq 5 ] || bad "expected 5 parts back"
[ -z "$(find remote-home -mindepth 1 ! -path '*/.parallel*')" ] ||
  bad "--cleanup left files on the remote: $(find remote-home -mindepth 1)"

[ "$failed" -eq 0 ] && echo "shard_ssh: all passed"
exit "$failed"
