# Release build on native runners: the library for each platform, then one packing job
# that puts every library into every FMU (and the SSP systems). Not run by this
# project's own CI (.ci/run), which builds Windows and arm64 by cross-compiling and
# cannot build for macOS; a public CI service runs this on a tag.
name: release

on:
  push:
    tags: ["v*"]
  workflow_dispatch:

jobs:
  library:
    strategy:
      matrix:
        include:
          - { os: ubuntu-22.04, triple: x86_64-unknown-linux-gnu, file: libsuspension_fmu.so }
          - { os: ubuntu-22.04-arm, triple: aarch64-unknown-linux-gnu, file: libsuspension_fmu.so }
          - { os: windows-2022, triple: x86_64-pc-windows-gnu, file: suspension_fmu.dll }
          - { os: macos-13, triple: x86_64-apple-darwin, file: libsuspension_fmu.dylib }
          - { os: macos-14, triple: aarch64-apple-darwin, file: libsuspension_fmu.dylib }
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - name: Rust toolchain for ${{ matrix.triple }}
        run: rustup toolchain install stable --profile minimal --target ${{ matrix.triple }}
      - name: Build the library
        shell: bash
        env:
          # Reproducible Windows DLL: no link timestamp; symbols stripped everywhere.
          CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUSTFLAGS: -C link-arg=-Wl,--no-insert-timestamp -C strip=symbols
          RUSTFLAGS: -C strip=symbols
        run: cargo build --release --locked --lib --target ${{ matrix.triple }} --target-dir target/cross
      - name: Test natively (the Rust suite)
        shell: bash
        run: cargo test --release --locked --lib --target ${{ matrix.triple }} --target-dir target/cross
      - uses: actions/upload-artifact@v4
        with:
          name: ${{ matrix.triple }}
          path: target/cross/${{ matrix.triple }}/release/${{ matrix.file }}

  pack:
    needs: library
    runs-on: ubuntu-22.04
    steps:
      - uses: actions/checkout@v4
      - name: Build the packer and the native library
        run: cargo build --release --locked
      - uses: actions/download-artifact@v4
        with:
          path: downloaded
      - name: Put each library where suspension pack looks for it
        run: |
          for triple in aarch64-unknown-linux-gnu x86_64-pc-windows-gnu x86_64-apple-darwin aarch64-apple-darwin; do
            mkdir -p target/cross/$triple/release
            cp downloaded/$triple/* target/cross/$triple/release/
          done
          cp downloaded/x86_64-unknown-linux-gnu/libsuspension_fmu.so target/release/
      - name: Pack every FMU and system
        run: target/release/suspension pack
      - uses: actions/upload-artifact@v4
        with:
          name: fmus
          path: |
            target/fmu/*.fmu
            target/fmu/fmi3/*.fmu
            target/ssp/*.ssp

  # The Python package: one abi3 wheel per platform, each carrying the FMUs of every
  # platform that the pack job made. `maturin build` packs what python/suspension_fmu/fmus
  # holds (pyproject.toml's include); `pip install .` packs them itself instead.
  wheels:
    needs: pack
    strategy:
      matrix:
        os: [ubuntu-22.04, ubuntu-22.04-arm, windows-2022, macos-13, macos-14]
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - uses: actions/download-artifact@v4
        with:
          name: fmus
          path: downloaded
      - name: Put the FMUs into the package
        shell: bash
        run: |
          mkdir -p python/suspension_fmu/fmus/fmi3
          cp downloaded/fmu/*.fmu python/suspension_fmu/fmus/
          cp downloaded/fmu/fmi3/*.fmu python/suspension_fmu/fmus/fmi3/
      - name: Build the wheel
        shell: bash
        run: |
          python -m pip install maturin==1.16.0
          maturin build --release --locked --out dist
      - uses: actions/upload-artifact@v4
        with:
          name: wheel-${{ matrix.os }}
          path: dist/*.whl
