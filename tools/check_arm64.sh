#!/usr/bin/env bash
# make check-arm64: the apf, tracker and gateway services on arm64 (a lab board), run on this x86_64 host
# under qemu-user emulation in a Debian bookworm arm64 root: the project installed from the index's aarch64
# wheels, each entry point started, a Zenoh session opened, and the services' pure-core tests run. The
# vision service is installed and imported only: OpenVINO inference under qemu-user is far too slow to run.
#
# Bookworm's Python is 3.11, which has no pyrealsense2 aarch64 wheel (the images use 3.12 for that reason);
# tests/deploy/test_wheels.py checks the images' own wheels, vision with realsense included.
#
# Needs root (debootstrap, chroot, mounts) and apt-get for debootstrap and qemu-user-static when absent.
# The root and the installed environments are kept under ARM64_BUILD (default build/arm64): a second run
# reuses them and only copies the source in again. Every mount made here is undone on exit.
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD

BUILD=$(realpath -m "${ARM64_BUILD:-build/arm64}")
ROOT=$BUILD/root
SUITE=bookworm
MIRROR=${ARM64_MIRROR:-http://deb.debian.org/debian}
# Emulated pip and pytest are slow, not stuck: these bound a command that really hangs.
STEP_TIMEOUT=${ARM64_STEP_TIMEOUT:-1800}
# The pure-core tests: the directories minus the files that open sockets, buses or network namespaces.
TESTS=(tests/apf tests/tracker tests/tello)
NOT_PURE=(
    tests/apf/test_service.py
    tests/tracker/test_client_source.py tests/tracker/test_service.py tests/tracker/test_sim_udp.py
    tests/tello/test_djitellopy_interop.py tests/tello/test_gateway_udp.py tests/tello/test_lab_flight.py
)

MOUNTS=()
BINFMT_MOUNTED=""

cleanup() {
    local status=$? i
    set +e # every undo is tried, and a sweep that finds nothing is no failure
    for ((i = ${#MOUNTS[@]} - 1; i >= 0; i--)); do
        umount -R "${MOUNTS[i]}" 2>/dev/null || umount -R -l "${MOUNTS[i]}" 2>/dev/null || true
    done
    # A debootstrap that failed half-way leaves its own proc and sys mounts in the root.
    findmnt -rn -o TARGET | grep -F "$BUILD/" | sort -r | while read -r target; do
        umount -R -l "$target" 2>/dev/null || true
    done
    if [ -n "$BINFMT_MOUNTED" ]; then umount /proc/sys/fs/binfmt_misc 2>/dev/null || true; fi
    exit "$status"
}
trap cleanup EXIT INT TERM

mount_here() { # mount_here TARGET MOUNT-ARGS...
    local target=$1
    shift
    mount "$@" "$target"
    MOUNTS+=("$target")
}

remove_tree() { # never through a mount point: a bound /dev under it would be emptied too
    if findmnt -rn -o TARGET | grep -qF "$1"; then
        echo "check-arm64: $1 still has mounts; not removing it" >&2
        exit 1
    fi
    rm -rf --one-file-system "$1"
}

seconds() { date +%s; }
report() { printf '%-28s %s\n' "$1" "$2" | tee -a "$BUILD/timings.txt"; }

if [ "$(id -u)" != 0 ]; then
    echo "check-arm64: needs root (debootstrap, chroot and mounts)" >&2
    exit 1
fi
mkdir -p "$BUILD"
: >"$BUILD/timings.txt"

# --- qemu-user-static and its binfmt handler -------------------------------------------------------------
need=()
command -v debootstrap >/dev/null || need+=(debootstrap)
[ -e /usr/lib/binfmt.d/qemu-aarch64.conf ] || need+=(qemu-user-static)
if [ ${#need[@]} -gt 0 ]; then
    apt-get install -y -qq "${need[@]}" >/dev/null || { apt-get update -qq && apt-get install -y -qq "${need[@]}"; }
fi
if [ ! -e /proc/sys/fs/binfmt_misc/register ]; then
    mount -t binfmt_misc binfmt_misc /proc/sys/fs/binfmt_misc
    BINFMT_MOUNTED=1
fi
if [ ! -e /proc/sys/fs/binfmt_misc/qemu-aarch64 ]; then
    # The F flag opens the interpreter now, so the chroot needs no qemu binary of its own.
    grep -v '^#' /usr/lib/binfmt.d/qemu-aarch64.conf | head -n 1 >/proc/sys/fs/binfmt_misc/register
fi

# --- the arm64 root: built once ---------------------------------------------------------------------------
start=$(seconds)
if [ -e "$ROOT/.marvin-root-complete" ]; then
    report "arm64 root (reused):" "$(($(seconds) - start)) s"
else
    [ -e "$ROOT.partial" ] && remove_tree "$ROOT.partial"
    [ -e "$ROOT" ] && remove_tree "$ROOT"
    timeout "$STEP_TIMEOUT" debootstrap --arch=arm64 --variant=minbase \
        --include=python3,python3-venv,python3-pip,ca-certificates "$SUITE" "$ROOT.partial" "$MIRROR" \
        >"$BUILD/debootstrap.log" 2>&1 || {
        tail -n 20 "$BUILD/debootstrap.log" >&2
        exit 1
    }
    touch "$ROOT.partial/.marvin-root-complete"
    mv "$ROOT.partial" "$ROOT"
    report "arm64 root (debootstrap):" "$(($(seconds) - start)) s"
fi
[ "$(chroot "$ROOT" uname -m)" = aarch64 ] || {
    echo "check-arm64: the root does not run as aarch64" >&2
    exit 1
}

cp /etc/resolv.conf "$ROOT/etc/resolv.conf"
# pip in the root trusts what the host's pip trusts (a network whose proxy re-signs TLS has its own CA).
cp "${PIP_CERT:-/etc/ssl/certs/ca-certificates.crt}" "$ROOT/etc/ssl/certs/marvin-host-ca.crt"
mount_here "$ROOT/proc" -t proc proc
mount_here "$ROOT/dev" --rbind /dev
mount --make-rslave "$ROOT/dev"
mkdir -p "$BUILD/pip-cache" "$ROOT/root/.cache/pip"
mount_here "$ROOT/root/.cache/pip" --bind "$BUILD/pip-cache"

# The source, as the image copies it, and the tests; editable installs below follow it.
src=$ROOT/opt/marvin
mkdir -p "$src"
for path in schemas services sim tests; do remove_tree "$src/$path"; done
tar -C "$REPO" --exclude=__pycache__ -cf - pyproject.toml README.md schemas services sim tests | tar -C "$src" -xf -

in_root() { # in_root VENV COMMAND...: run in the arm64 root with that venv first on PATH
    local venv=$1
    shift
    timeout "$STEP_TIMEOUT" chroot "$ROOT" /usr/bin/env -i HOME=/root LANG=C.UTF-8 \
        PATH="$venv/bin:/usr/sbin:/usr/bin:/sbin:/bin" PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_ROOT_USER_ACTION=ignore \
        PIP_CERT=/etc/ssl/certs/marvin-host-ca.crt \
        "$@"
}

install_once() { # install_once VENV LABEL PIP-ARGS...: (re)installed when pyproject.toml or the arguments change
    local venv=$1 label=$2
    shift 2
    local key
    key=$(cat pyproject.toml <(printf '%s\n' "$@") | sha256sum | cut -d' ' -f1)
    start=$(seconds)
    if [ "$(cat "$ROOT$venv/.marvin-installed" 2>/dev/null)" = "$key" ]; then
        report "install $label (reused):" "$(($(seconds) - start)) s"
        return
    fi
    [ -e "$ROOT$venv" ] && remove_tree "$ROOT$venv"
    in_root /usr/bin python3 -m venv "$venv"
    in_root "$venv" python -m pip install --quiet "$@"
    echo "$key" >"$ROOT$venv/.marvin-installed"
    report "install $label:" "$(($(seconds) - start)) s"
}

dev_pin() { # the dev extra's own requirement for a test tool
    python3 -c 'import sys, tomllib; dev = tomllib.load(open("pyproject.toml", "rb"))["project"]["optional-dependencies"]["dev"]
print(next(d for d in dev if d.split(">")[0].split("=")[0].strip() == sys.argv[1]))' "$1"
}

# --- apf, tracker, gateway: their extras alone, then their entry points ------------------------------------
SVC=/opt/venv
install_once "$SVC" "apf,tracker,gateway" -e '/opt/marvin[apf,tracker,gateway]'
start=$(seconds)
for script in marvin-apf marvin-tracker-bridge marvin-tello-gateway marvin; do
    in_root "$SVC" "$script" --help >/dev/null
done
in_root "$SVC" python - <<'EOF'
import threading

import zenoh

config = zenoh.Config.from_json5('{"scouting": {"multicast": {"enabled": false}}}')
heard = threading.Event()
with zenoh.open(config) as session:
    subscriber = session.declare_subscriber("marvin/check-arm64", lambda sample: heard.set())
    session.put("marvin/check-arm64", b"aarch64")
    assert heard.wait(30), "a Zenoh put on arm64 did not reach its own subscriber"
EOF
report "entry points and Zenoh:" "$(($(seconds) - start)) s"

# --- their pure-core tests: the simulator builds their scenes, so the sim extra and the test tools join ---
install_once "$SVC-tests" "+sim and test tools" -e '/opt/marvin[apf,tracker,gateway,sim]' \
    "$(dev_pin pytest)" "$(dev_pin hypothesis)"
ignore=()
for path in "${NOT_PURE[@]}"; do ignore+=("--ignore=$path"); done
start=$(seconds)
in_root "$SVC-tests" sh -c 'cd /opt/marvin && exec python -m pytest -q -p no:cacheprovider -m "not netns and not slow" "$@"' \
    sh "${ignore[@]}" "${TESTS[@]}" | tail -n 5
report "pure-core tests:" "$(($(seconds) - start)) s"

# --- vision: install and import only ------------------------------------------------------------------------
install_once /opt/venv-vision "vision" -e '/opt/marvin[vision]'
start=$(seconds)
in_root /opt/venv-vision python -c 'import cv2, onnx, openvino; import services.vision.service; print("vision imports:", "openvino", openvino.__version__, "opencv", cv2.__version__)'
in_root /opt/venv-vision marvin-vision --help >/dev/null
report "vision import check:" "$(($(seconds) - start)) s"

echo "check-arm64: passed (figures in $BUILD/timings.txt)"
