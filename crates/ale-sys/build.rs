//! Builds ALE 0.6.0's C library (`ale-c-lib-static` of its CMakeLists.txt) from the sources
//! under `ale/` with the `cc` crate: the same source files (every `*.c`, `*.cpp`, `*.cxx`
//! of the modules CMakeLists.txt lists, the OS-dependent files, `ale_interface.cpp` and
//! `ale_py/ale_c_wrapper.cpp`), the same definitions and the same optimisation (`-O3
//! -fomit-frame-pointer`, C++11, `NDEBUG` as cmake's Release adds it). zlib is ALE's own
//! copy (`src/external/zlib`), compiled as C and archived with the rest, so nothing is
//! linked from the system but the C++ runtime (which `cc` names).

use std::path::{Path, PathBuf};

/// The module directories of ALE's CMakeLists.txt (`set(MODULES ...)`), under `src/`.
const MODULES: [&str; 11] = [
    "common",
    "controllers",
    "emucore",
    "emucore/m6502/src",
    "emucore/m6502/src/bspf/src",
    "environment",
    "games",
    "games/supported",
    "external",
    "external/TinyMT",
    "external/zlib",
];

/// The files of `dir` (not recursive) whose extension is one of `exts`, sorted so that the
/// archive is the same on every machine.
fn sources(dir: &Path, exts: &[&str]) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("ale-sys: cannot read {}: {e}", dir.display()))
        .map(|entry| entry.expect("ale-sys: a directory entry").path())
        .filter(|p| {
            p.extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| exts.contains(&e))
        })
        .collect();
    files.sort();
    files
}

fn main() {
    let ale = Path::new(env!("CARGO_MANIFEST_DIR")).join("ale");
    let src = ale.join("src");
    let windows = std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("windows");
    let mut includes: Vec<PathBuf> = vec![src.clone(), src.join("os_dependent")];
    includes.extend(MODULES.iter().map(|m| src.join(m)));

    let configure = |build: &mut cc::Build| {
        build
            .includes(&includes)
            .define("HAVE_INTTYPES", None)
            .define("NDEBUG", None)
            .opt_level(3)
            .flag_if_supported("-fomit-frame-pointer")
            .debug(false)
            .warnings(false);
        if windows {
            build.define("WIN32", "1");
        }
    };

    // zlib (the only C sources), compiled as C and archived with the C++ below.
    let mut c = cc::Build::new();
    configure(&mut c);
    for m in MODULES {
        c.files(sources(&src.join(m), &["c"]));
    }
    let zlib_objects = c.compile_intermediates();

    let mut cpp = cc::Build::new();
    configure(&mut cpp);
    cpp.cpp(true)
        .std("c++11")
        .define("__STDC_CONSTANT_MACROS", None)
        .objects(zlib_objects);
    for m in MODULES {
        cpp.files(sources(&src.join(m), &["cpp", "cxx"]));
    }
    let os = if windows {
        ["SettingsWin32.cxx", "OSystemWin32.cxx", "FSNodeWin32.cxx"]
    } else {
        ["SettingsUNIX.cxx", "OSystemUNIX.cxx", "FSNodePOSIX.cxx"]
    };
    cpp.files(os.iter().map(|f| src.join("os_dependent").join(f)))
        .file(src.join("ale_interface.cpp"))
        .file(ale.join("ale_py/ale_c_wrapper.cpp"))
        .include(ale.join("ale_py"))
        .compile("ale_c_static");

    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=ale");
}
