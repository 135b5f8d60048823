# Sourced by the scripts: make sure the pinned Python environment in .venv exists and
# matches requirements.txt, creating or updating it when it does not (quiet when
# nothing changes). Afterwards $VENV_PYTHON is its interpreter.
# Needs: $root (the repository root). Honours $PYTHON (default python3).
ensure_venv() {
    local venv="$root/.venv"
    local stamp="$venv/.requirements.sha256"
    local want
    want="$(sha256sum "$root/requirements.txt" | cut -d' ' -f1)"
    if [[ ! -x "$venv/bin/python" || "$(cat "$stamp" 2>/dev/null)" != "$want" ]]; then
        local python="${PYTHON:-python3}"
        if ! command -v "$python" >/dev/null 2>&1; then
            echo "$(basename "$0"): $python is not installed; Python 3.11 with venv is needed" >&2
            exit 2
        fi
        echo "== installing the pinned Python environment into .venv (first use; about a minute)" >&2
        rm -rf "$venv"
        "$python" -m venv "$venv" \
            && "$venv/bin/pip" install --quiet --disable-pip-version-check -r "$root/requirements.txt" \
            || { echo "$(basename "$0"): could not install .venv from requirements.txt" >&2; rm -rf "$venv"; exit 2; }
        # ecospy's wheel ships its out-of-process programs without the run bit.
        chmod +x "$venv"/lib/python3*/site-packages/ecospy/binaries/{ecos,proxyfmu} 2>/dev/null || true
        echo "$want" > "$stamp"
    fi
    VENV_PYTHON="$venv/bin/python"
}
