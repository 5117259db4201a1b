//! The platform binaries of every packaged FMU, read with the `object` crate: each exports
//! exactly the FMI 2.0 and 3.0 functions; the FMI 3.0 edition has one folder per architecture
//! and system, aarch64-linux among them; the win64 DLL needs only DLLs that Windows has; the
//! darwin64 file is universal (x86_64 and arm64), names itself `@rpath/<model>.dylib`, needs
//! macOS 11.0 and only system libraries, and the page hashes of its code signatures match its
//! bytes (macOS loads no arm64 code whose signature does not). darwin64 binaries cannot run
//! here, so this is what is checked of them.

mod common;

use std::collections::BTreeSet;

use common::*;
use object::macho;
use object::read::macho::{FatArch, LoadCommandVariant, MachOFatFile32, MachOFile64};
use object::{Object, ObjectKind};
use sha2::{Digest, Sha256};

/// One library serves both editions, so it exports both APIs and nothing else.
fn fmi_set(prefix: &str) -> BTreeSet<String> {
    FMI2_FUNCTIONS.iter().chain(FMI3_FUNCTIONS.iter()).map(|f| format!("{prefix}{f}")).collect()
}

fn exports(image: &[u8]) -> BTreeSet<String> {
    let file = object::File::parse(image).expect("an object file");
    file.exports().unwrap().map(|e| String::from_utf8_lossy(e.unwrap().name().name().expect("exported by name")).into_owned()).collect()
}

/// The binaries in the FMU at `path` against the `(folder, extension)` pairs expected.
fn assert_binaries(model: &str, path: &std::path::Path, platforms: &[(&str, &str)]) {
    let archive = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let binaries: BTreeSet<String> = archive.file_names().map(|n| n.unwrap().into_owned()).filter(|n| n.starts_with("binaries/")).collect();
    let expected: BTreeSet<String> = platforms.iter().map(|(p, e)| format!("binaries/{p}/{model}.{e}")).collect();
    assert_eq!(binaries, expected, "{}", path.display());
}

#[test]
fn every_fmu_holds_a_binary_for_each_platform_and_no_other() {
    for model in models() {
        assert_binaries(model, &fmu(model), &[("darwin64", "dylib"), ("linux64", "so"), ("win64", "dll")]);
    }
}

#[test]
fn every_fmi3_fmu_holds_a_binary_for_each_architecture_and_system_and_no_other() {
    let platforms = [
        ("aarch64-darwin", "dylib"),
        ("aarch64-linux", "so"),
        ("x86_64-darwin", "dylib"),
        ("x86_64-linux", "so"),
        ("x86_64-windows", "dll"),
    ];
    for model in models() {
        assert_binaries(model, &fmu3(model), &platforms);
    }
}

#[test]
fn aarch64_linux_is_an_arm64_library_that_exports_exactly_the_fmi_functions() {
    for model in models() {
        let so = fmi3_entry(model, &format!("binaries/aarch64-linux/{model}.so"));
        let file = object::File::parse(&*so).unwrap();
        assert_eq!(file.architecture(), object::Architecture::Aarch64, "{model}");
        assert_eq!(file.kind(), ObjectKind::Dynamic, "{model}");
        assert_eq!(exports(&so), fmi_set(""), "{model}");
        // The FMI 3.0 x86_64-linux library is the FMI 2.0 linux64 one.
        assert_eq!(
            fmi3_entry(model, &format!("binaries/x86_64-linux/{model}.so")),
            fmu_entry(model, &format!("binaries/linux64/{model}.so"))
        );
    }
}

#[test]
fn linux64_and_win64_export_exactly_the_fmi_functions() {
    for model in models() {
        let so = fmu_entry(model, &format!("binaries/linux64/{model}.so"));
        assert_eq!(exports(&so), fmi_set(""), "{model}.so");
        let dll = fmu_entry(model, &format!("binaries/win64/{model}.dll"));
        assert_eq!(exports(&dll), fmi_set(""), "{model}.dll");
    }
}

#[test]
fn win64_is_an_x86_64_dll_that_needs_only_windows_system_dlls() {
    // Shipped with Windows 10 and later; anything else (libgcc_s_seh-1.dll,
    // libwinpthread-1.dll, a C++ runtime) would have to be installed beside the FMU.
    const SYSTEM: [&str; 8] = [
        "kernel32.dll",
        "ntdll.dll",
        "msvcrt.dll",
        "advapi32.dll",
        "userenv.dll",
        "ws2_32.dll",
        "bcryptprimitives.dll",
        "api-ms-win-core-synch-l1-2-0.dll",
    ];
    for model in models() {
        let dll = fmu_entry(model, &format!("binaries/win64/{model}.dll"));
        let file = object::File::parse(&*dll).unwrap();
        assert_eq!(file.architecture(), object::Architecture::X86_64);
        assert_eq!(file.kind(), ObjectKind::Dynamic);
        let libraries: BTreeSet<String> =
            file.imports().unwrap().map(|i| String::from_utf8_lossy(i.unwrap().library()).to_ascii_lowercase()).collect();
        assert!(libraries.contains("kernel32.dll"), "{libraries:?}");
        let foreign: Vec<&String> = libraries.iter().filter(|l| !SYSTEM.contains(&l.as_str())).collect();
        assert!(foreign.is_empty(), "{model}.dll needs {foreign:?}");
    }
}

/// The thin images of a universal binary, checked to be one x86_64 and one arm64 slice at
/// 16 KiB boundaries.
fn slices(fat: &[u8]) -> Vec<(macho::CpuType, &[u8])> {
    let file = MachOFatFile32::parse(fat).expect("a universal (fat) Mach-O file");
    let arches = file.arches();
    let types: BTreeSet<u32> = arches.iter().map(|a| a.cputype().0).collect();
    assert_eq!(types, BTreeSet::from([macho::CPU_TYPE_X86_64.0, macho::CPU_TYPE_ARM64.0]));
    for a in arches {
        assert_eq!(a.align(), 14);
        assert_eq!(a.offset() % (1 << 14), 0);
    }
    arches.iter().map(|a| (a.cputype(), a.data(fat).unwrap())).collect()
}

#[test]
fn darwin64_is_universal_and_each_slice_exports_exactly_the_fmi_functions() {
    for model in models() {
        let fat = fmu_entry(model, &format!("binaries/darwin64/{model}.dylib"));
        for (cpu, image) in slices(&fat) {
            let file = MachOFile64::<object::Endianness>::parse(image).unwrap();
            assert_eq!(file.kind(), ObjectKind::Dynamic);
            // Mach-O symbols carry a leading underscore.
            assert_eq!(exports(image), fmi_set("_"), "{model} {cpu:?}");
        }
    }
}

#[test]
fn darwin64_names_itself_relatively_needs_macos_11_and_only_system_libraries() {
    let build_folder = env!("CARGO_MANIFEST_DIR").as_bytes();
    for model in models() {
        let fat = fmu_entry(model, &format!("binaries/darwin64/{model}.dylib"));
        for (cpu, image) in slices(&fat) {
            let file = MachOFile64::<object::Endianness>::parse(image).unwrap();
            let endian = file.endian();
            let (mut id, mut minos, mut dependencies) = (None, None, Vec::new());
            let mut commands = file.macho_load_commands().unwrap();
            while let Some(command) = commands.next().unwrap() {
                match command.variant().unwrap() {
                    LoadCommandVariant::IdDylib(d) => id = Some(command.string(endian, d.dylib.name).unwrap().to_vec()),
                    LoadCommandVariant::Dylib(d) => {
                        dependencies.push(String::from_utf8_lossy(command.string(endian, d.dylib.name).unwrap()).into_owned())
                    }
                    LoadCommandVariant::BuildVersion(b, _) => {
                        assert_eq!(b.platform.get(endian), macho::PLATFORM_MACOS);
                        minos = Some(b.minos.get(endian).0);
                    }
                    _ => {}
                }
            }
            assert_eq!(String::from_utf8(id.unwrap()).unwrap(), format!("@rpath/{model}.dylib"), "{cpu:?}");
            assert_eq!(minos, Some(11 << 16), "{model} {cpu:?} minimum macOS");
            assert!(!dependencies.is_empty());
            for d in &dependencies {
                assert!(d.starts_with("/usr/lib/") || d.starts_with("/System/Library/"), "{model} {cpu:?} needs {d}");
            }
            // Nothing of this machine's paths is left in the load commands.
            let header_end = 32 + u32::from_le_bytes(image[20..24].try_into().unwrap()) as usize;
            assert!(!image[..header_end].windows(build_folder.len()).any(|w| w == build_folder), "{model} {cpu:?}");
        }
    }
}

#[test]
fn darwin64_code_signature_hashes_match_the_pages() {
    for model in models() {
        let fat = fmu_entry(model, &format!("binaries/darwin64/{model}.dylib"));
        let mut signed = Vec::new();
        for (cpu, image) in slices(&fat) {
            let file = MachOFile64::<object::Endianness>::parse(image).unwrap();
            let endian = file.endian();
            let mut commands = file.macho_load_commands().unwrap();
            while let Some(command) = commands.next().unwrap() {
                if command.cmd() != macho::LC_CODE_SIGNATURE {
                    continue;
                }
                let LoadCommandVariant::LinkeditData(data) = command.variant().unwrap() else { panic!("LC_CODE_SIGNATURE") };
                let signature = data.code_signature(endian, image).unwrap();
                let mut blobs = signature.blobs();
                let mut directories = 0;
                while let Some(blob) = blobs.next().unwrap() {
                    let Some(cd) = blob.code_directory().unwrap() else { continue };
                    directories += 1;
                    let header = cd.header();
                    assert_eq!(header.hash_type, macho::CS_HASHTYPE_SHA256);
                    let page = 1usize << header.page_size;
                    let limit = cd.code_limit() as usize;
                    let slots = header.n_code_slots.get(object::BigEndian);
                    assert_eq!(slots as usize, limit.div_ceil(page));
                    assert_eq!(limit, data.dataoff.get(endian) as usize, "the signature covers everything before it");
                    for i in 0..slots {
                        let start = i as usize * page;
                        let bytes = &image[start..limit.min(start + page)];
                        assert_eq!(cd.code_hash(i).unwrap(), &Sha256::digest(bytes)[..], "{model} {cpu:?} page {i}");
                    }
                }
                assert_eq!(directories, 1, "{model} {cpu:?}");
                signed.push(cpu);
            }
        }
        assert!(signed.contains(&macho::CPU_TYPE_ARM64), "{model}: the arm64 slice is not signed");
    }
}
