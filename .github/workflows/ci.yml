# Every push: the README's test command on Linux, as on the development machine.
# A tag (v*): the FMUs built on each platform, merged into one archive per FMU and FMI version
# by the packers (`--add-binary`), each merged archive checked by fmpy on each platform, and
# the archives published as the tag's release.
#
# Only Linux (x86_64) is built and tested on the development machine; Windows and macOS are
# built and tested only here (README.md, docs/fmi-export.md "Platforms").
name: ci

on:
  push:
    branches: ["**"]
    tags: ["v*"]
  pull_request:

permissions:
  contents: read

env:
  CARGO_TERM_COLOR: always

jobs:
  test:
    name: test (Linux)
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
        with:
          components: rustfmt, clippy
      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"
      # The README's test command: system packages (libclang, MinGW-w64), the venv with fmpy,
      # the FMUs, the master, fmt, clippy, every test.
      - run: bash scripts/test.sh

  build:
    name: build (${{ matrix.platform }})
    if: startsWith(github.ref, 'refs/tags/')
    needs: test
    strategy:
      fail-fast: false
      matrix:
        include:
          - os: ubuntu-latest
            platform: x86_64-linux
          - os: windows-latest
            platform: x86_64-windows
          - os: macos-14
            platform: aarch64-darwin
          - os: macos-13
            platform: x86_64-darwin
    runs-on: ${{ matrix.os }}
    defaults:
      run:
        shell: bash
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      # bindgen (fmi-sys) finds libclang here on the Windows image; elsewhere by itself.
      - if: runner.os == 'Windows'
        run: echo 'LIBCLANG_PATH=C:\Program Files\LLVM\bin' >> "$GITHUB_ENV"
      # Each platform's own archives (target/fmu/) and stripped libraries
      # (target/fmu-stripped/: lib<name>.so, lib<name>.dylib, <name>.dll).
      - run: bash scripts/build-fmus.sh
      - run: mkdir -p dist/${{ matrix.platform }} && cp target/fmu-stripped/* dist/${{ matrix.platform }}/
      # FMI 2.0 has one macOS folder, darwin64, for both processors: a universal library of
      # the arm64 build and an x86_64 build made beside it.
      - name: universal library for darwin64
        if: matrix.platform == 'aarch64-darwin'
        run: |
          rustup target add x86_64-apple-darwin
          cargo build --release --quiet --target x86_64-apple-darwin -p active-auxiliary-bearing-fmu -p rotor-amb-fmu
          mkdir -p dist/darwin64
          for lib in active_auxiliary_bearing rotor_amb; do
            lipo -create -output "dist/darwin64/lib$lib.dylib" \
              "target/release/lib$lib.dylib" "target/x86_64-apple-darwin/release/lib$lib.dylib"
            strip -x "dist/darwin64/lib$lib.dylib"
          done
      - uses: actions/upload-artifact@v4
        with:
          name: libs-${{ matrix.platform }}
          path: dist/
          if-no-files-found: error

  merge:
    name: merge
    needs: build
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - uses: actions/download-artifact@v4
        with:
          pattern: libs-*
          path: dist
          merge-multiple: true
      # This machine's own build (the Linux library and the packers), then every platform
      # merged in: release/<modelIdentifier>.fmu (FMI 3.0) and release/fmi2/ (FMI 2.0).
      - run: bash scripts/build-fmus.sh
      - run: bash scripts/merge-fmus.sh dist release
      - uses: actions/upload-artifact@v4
        with:
          name: merged-fmus
          path: release/
          if-no-files-found: error

  check:
    name: check (${{ matrix.platform }})
    needs: merge
    strategy:
      fail-fast: false
      matrix:
        include:
          - os: ubuntu-latest
            platform: x86_64-linux
          - os: windows-latest
            platform: x86_64-windows
          - os: macos-14
            platform: aarch64-darwin
          - os: macos-13
            platform: x86_64-darwin
    runs-on: ${{ matrix.os }}
    defaults:
      run:
        shell: bash
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"
      - run: python -m pip install --quiet fmpy==0.3.32 numpy
      - uses: actions/download-artifact@v4
        with:
          name: merged-fmus
          path: release
      # fmpy validate and an fmpy simulation (Co-Simulation and Model Exchange) of each merged
      # archive, FMI 3.0 and FMI 2.0, with this system's binary.
      - run: python scripts/check-fmus.py release/*.fmu release/fmi2/*.fmu
      # The master on this system: it picks this platform's folder and loads the library.
      - uses: dtolnay/rust-toolchain@stable
      - if: runner.os == 'Windows'
        run: echo 'LIBCLANG_PATH=C:\Program Files\LLVM\bin' >> "$GITHUB_ENV"
      - run: cargo build --release --quiet --bin aab
      - run: |
          for fmu in release/*.fmu release/fmi2/*.fmu; do
            for interface in cs me; do
              target/release/aab simulate --quiet --fmu "m=$fmu" --interface "m=$interface" \
                --stop-time 1e-3 --step 1e-4
            done
          done

  release:
    name: release
    needs: check
    runs-on: ubuntu-latest
    permissions:
      contents: write
    steps:
      - uses: actions/download-artifact@v4
        with:
          name: merged-fmus
          path: release
      # One file name per asset: the FMI 2.0 twins get a suffix.
      - run: |
          for f in release/fmi2/*.fmu; do
            mv "$f" "release/$(basename "$f" .fmu)-fmi2.fmu"
          done
      - uses: softprops/action-gh-release@v2
        with:
          files: release/*.fmu
