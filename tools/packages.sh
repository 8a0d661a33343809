# packages.sh: sourced by demo.sh and test.sh. need_packages PKG... installs
# the Debian packages that are missing when run as root, and otherwise
# prints the one apt line needed and exits.
need_packages() {
    missing=""
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
    done
    [ -z "$missing" ] && return 0
    if [ "$(id -u)" -ne 0 ]; then
        echo "ilumina needs these Debian packages; as root, run:"
        echo "    apt-get install -y$missing"
        exit 1
    fi
    echo "installing:$missing"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
}
