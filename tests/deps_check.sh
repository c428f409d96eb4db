#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# deps_check.sh BUILD_DIR - the build reads the packages' flags only after `make deps`
# has installed them, and the user's CFLAGS, CPPFLAGS and LDFLAGS add to the
# build's flags instead of replacing them.
# A fresh machine is simulated in a temporary build folder: a fake pkg-config first on
# PATH fails (and logs the call) until a stamp exists, and the deps step (DEPS=) only
# creates that stamp. A Makefile that calls pkg-config when it is parsed, before the
# deps step, fails here. BUILD_DIR is not used: the check builds in its own folder.
# Also: the compiler is gcc unless CC says otherwise; a change of .ci/deps reruns only the
# deps step; goals of two subsets in one make are refused.
# Prints "ok - ..." / "not ok - ..." per check; exits 1 if any failed. About 3 s.
src=$(cd "$(dirname "$0")/.." && pwd)
real=$(command -v pkg-config) || { echo "not ok - no pkg-config on PATH"; exit 1; }
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
failed=0
ok() { echo "ok - $1"; }
no() {
	echo "not ok - $1"
	failed=1
}

mkdir "$tmp/bin"
cat > "$tmp/bin/pkg-config" << EOF
#!/bin/sh
# the packages are "installed" once the stamp exists
if [ ! -f "$tmp/installed" ]; then
	echo "pkg-config \$* (before the deps step)" >> "$tmp/early.log"
	exit 1
fi
exec "$real" "\$@"
EOF
chmod +x "$tmp/bin/pkg-config"
# make's own variables from a calling make (make test CFLAGS=...) are not this check's
unset MAKEFLAGS MAKELEVEL MFLAGS
export PATH="$tmp/bin:$PATH"
b=$tmp/b
mk() { make -C "$src" --no-print-directory B="$b" DEPS="touch $tmp/installed" "$@"; }

# 1. a first build on the "fresh machine": the renderer (one file, two packages)
mk "$b/render" > "$tmp/build.log" 2>&1
rc=$?
if [ -s "$tmp/early.log" ]; then
	no "flags read before the deps step: $(head -n 2 "$tmp/early.log" | tr '\n' ';')"
else
	ok "no pkg-config call before the deps step"
fi
[ "$rc" -eq 0 ] && [ -x "$b/render" ] && ok "the first build links (render)" \
	|| no "the first build failed: $(tail -n 3 "$tmp/build.log" | tr '\n' ' ')"

# 2. the link lines carry the packages' libraries; the user's flags add to the build's
mk -n "$b/mpf" CFLAGS='-O3 -march=native' CPPFLAGS=-DDEPS_CHECK LDFLAGS=-L/deps/check > "$tmp/n.log" 2>&1
link=$(grep -e "-o $b/mpf " "$tmp/n.log")
compile=$(grep -e "-c -o $b/solver/mpf.o" "$tmp/n.log")  # not built by step 1
has() { # has TEXT WORD...
	t=" $1 "
	shift
	for w; do case $t in *" $w "*) ;; *) return 1 ;; esac; done
}
has "$link" -linih -lgsl -lcholmod && ok "the link of mpf has -linih -lgsl -lcholmod" \
	|| no "the link of mpf lacks the packages' libraries: $link"
has "$compile" -I/usr/include/suitesparse -O3 -march=native -DDEPS_CHECK -std=c11 \
	&& ok "CFLAGS and CPPFLAGS on the command line add to the build's compile flags" \
	|| no "a command-line CFLAGS or CPPFLAGS replaced the build's flags: $compile"
has "$link" -L/deps/check -fopenmp && ok "LDFLAGS on the command line adds to the link flags" \
	|| no "LDFLAGS lost: $link"
[ ! -s "$tmp/early.log" ] || no "pkg-config was called before the deps step (2)"
# 3. the compiler is gcc unless CC is given (make's default cc is not taken)
cc1=$(mk -n "$b/solver/kernel.o" -W solver/kernel.c 2>&1 | grep -e "-c -o $b/solver/kernel.o")
case "$cc1" in gcc\ *) ok "the default compiler is gcc" ;; *) no "the default compiler is not gcc: $cc1" ;; esac
cc2=$(mk -n "$b/solver/kernel.o" -W solver/kernel.c CC=clang 2>&1 | grep -e "-c -o $b/solver/kernel.o")
case "$cc2" in clang\ *) ok "CC=clang is used" ;; *) no "CC=clang is not used: $cc2" ;; esac
# 4. a change of .ci/deps runs the deps step again and rebuilds no object
redo=$(mk -n -W .ci/deps "$b/render" 2>&1)
case "$redo" in *"touch $tmp/installed"*) ok "a changed .ci/deps runs the deps step again" ;;
	*) no "a changed .ci/deps does not run the deps step: $redo" ;; esac
if echo "$redo" | grep -q -e " -c -o "; then no "a changed .ci/deps rebuilds objects: $(echo "$redo" | grep -c -e ' -c -o ') compiles"
else ok "a changed .ci/deps rebuilds no object"; fi
# 5. one make judges one subset: goals of the full and the CI subset together are refused
both=$(mk -n verify gate-ci 2>&1)
rc=$?
[ "$rc" -ne 0 ] && case "$both" in *"one make judges one subset"*) true ;; *) false ;; esac \
	&& ok "make verify gate-ci is refused with the reason" || no "make verify gate-ci was not refused: $(echo "$both" | tail -n 2)"
[ "$failed" -eq 0 ] || sed 's/^/# /' "$tmp/build.log" | tail -n 20
exit $failed
