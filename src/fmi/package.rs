//! Packing an FMU of any version: a zip archive with `modelDescription.xml`,
//! `documentation/index.html` and the shared library under
//! `binaries/<platform>/<modelIdentifier>.<ext>` (the version names the platform folder). One cdylib serves every model of both versions,
//! so each FMU gets a copy of the same library renamed to its model identifier; the instance
//! picks its model by GUID (FMI 3.0: instantiation token).

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use zip::CompressionMethod;
use zip::write::{SimpleFileOptions, ZipWriter};

use super::documentation::documentation_html;
use super::model::ModelDescription;
use super::version::Version;

/// The file name cargo gives this crate's cdylib, e.g. `libspacerobot_fmu.so`.
pub fn cdylib_file_name() -> String {
    format!(
        "{}{}{}",
        std::env::consts::DLL_PREFIX,
        env!("CARGO_CRATE_NAME"),
        std::env::consts::DLL_SUFFIX
    )
}

/// What goes into an FMU besides the binary and the modelDescription.xml.
pub struct FmuDocs<'a> {
    /// What the model is (an HTML fragment).
    pub intro_html: &'a str,
    /// References and licence, shared by every FMU of the project.
    pub about_html: &'a str,
    /// Files under `resources/`: (path inside `resources/`, contents).
    pub resources: &'a [(String, Vec<u8>)],
}

/// The archive paths and contents of an FMU of version `V`, in the order they are written.
pub fn fmu_entries<V: Version>(
    desc: &ModelDescription,
    library: &[u8],
    docs: &FmuDocs<'_>,
) -> Result<Vec<(String, Vec<u8>)>, String> {
    let xml = V::try_model_description_xml(desc)?;
    let mut entries = vec![
        ("modelDescription.xml".into(), xml.into_bytes()),
        (
            format!(
                "binaries/{}/{}.{}",
                V::platform_folder(),
                desc.model_identifier,
                std::env::consts::DLL_EXTENSION
            ),
            library.to_vec(),
        ),
        (
            "documentation/index.html".into(),
            documentation_html::<V>(desc, docs.intro_html, docs.about_html).into_bytes(),
        ),
    ];
    for (path, data) in docs.resources {
        entries.push((format!("resources/{path}"), data.clone()));
    }
    Ok(entries)
}

/// Writes the FMU of `desc` in version `V` to `out` (through a temporary file renamed at the
/// end, so a failed run never leaves a half-written FMU), with the library read from `cdylib`.
pub fn write_fmu<V: Version>(
    desc: &ModelDescription,
    cdylib: &Path,
    docs: &FmuDocs<'_>,
    out: &Path,
) -> io::Result<()> {
    let partial = write_partial_fmu::<V>(desc, cdylib, docs, out)?;
    fs::rename(&partial, out).inspect_err(|_| {
        let _ = fs::remove_file(&partial);
    })
}

/// Writes the FMU to `<out>.partial` and returns that path, for callers that write several
/// FMUs and rename them only when all are written. Nothing is left behind on error.
pub fn write_partial_fmu<V: Version>(
    desc: &ModelDescription,
    cdylib: &Path,
    docs: &FmuDocs<'_>,
    out: &Path,
) -> io::Result<PathBuf> {
    let library = fs::read(cdylib)
        .map_err(|e| io::Error::new(e.kind(), format!("reading {}: {e}", cdylib.display())))?;
    let entries = fmu_entries::<V>(desc, &library, docs).map_err(io::Error::other)?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        fs::create_dir_all(dir)?;
    }
    let partial = PathBuf::from(format!("{}.partial", out.display()));
    write_zip(&partial, &entries)
        .map(|()| partial.clone())
        .inspect_err(|_| {
            let _ = fs::remove_file(&partial);
        })
}

fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) -> io::Result<()> {
    let mut zip = ZipWriter::new(fs::File::create(path)?);
    // A fixed timestamp (1980-01-01) keeps the archive reproducible.
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::DEFAULT)
        .unix_permissions(0o644);
    for (name, data) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(io::Error::other)?;
        zip.write_all(data)?;
    }
    zip.finish().map_err(io::Error::other)?.sync_all()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model::{Causality, DefaultExperiment, VarType, Variability, Variable};
    use crate::fmi::version::TestVersion;
    use std::io::Read;

    fn desc() -> ModelDescription {
        ModelDescription {
            model_name: "Tiny".into(),
            model_identifier: "Tiny".into(),
            description: String::new(),
            version: "0".into(),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 0.1,
            },
            log_categories: vec![],
            identity: String::new(),
            provides_derivatives: false,
            variables: vec![Variable {
                unit: Some("m"),
                ..Variable::new(
                    "x",
                    0,
                    VarType::Real,
                    Causality::Output,
                    Variability::Continuous,
                )
            }],
        }
    }

    fn temp_dir(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("fmi-pack-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn fmu_is_a_deflated_zip_with_the_three_parts() {
        let dir = temp_dir("zip");
        let lib = dir.join("libfake.so");
        let library: Vec<u8> = (0..10_000u32).map(|i| (i % 7) as u8).collect();
        fs::write(&lib, &library).unwrap();
        let out = dir.join("dist/Tiny.fmu");
        let docs = FmuDocs {
            intro_html: "<p>tiny</p>",
            about_html: "",
            resources: &[],
        };
        write_fmu::<TestVersion>(&desc(), &lib, &docs, &out).unwrap();
        assert!(!dir.join("dist/Tiny.fmu.partial").exists());

        let mut zip = zip::ZipArchive::new(fs::File::open(&out).unwrap()).unwrap();
        let names: Vec<String> = zip.file_names().map(|n| n.unwrap().into_owned()).collect();
        let binary = format!(
            "binaries/test-platform/Tiny.{}",
            std::env::consts::DLL_EXTENSION
        );
        assert_eq!(names.len(), 3);
        for expected in [
            "modelDescription.xml",
            binary.as_str(),
            "documentation/index.html",
        ] {
            assert!(
                names.iter().any(|n| n == expected),
                "{expected} in {names:?}"
            );
        }
        assert!(names.iter().all(|n| !n.contains('\\')));

        let mut read = |name: &str| {
            let mut f = zip.by_name(name).unwrap();
            assert_eq!(f.compression(), CompressionMethod::Deflated);
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            data
        };
        assert_eq!(read(&binary), library);
        let xml = String::from_utf8(read("modelDescription.xml")).unwrap();
        assert_eq!(
            xml,
            TestVersion::try_model_description_xml(&desc()).unwrap()
        );
        let html = String::from_utf8(read("documentation/index.html")).unwrap();
        assert!(html.contains("<p>tiny</p>"));
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn packing_is_reproducible() {
        let dir = temp_dir("repro");
        let lib = dir.join("lib.so");
        fs::write(&lib, b"not really a library").unwrap();
        let docs = FmuDocs {
            intro_html: "",
            about_html: "",
            resources: &[],
        };
        write_fmu::<TestVersion>(&desc(), &lib, &docs, &dir.join("a.fmu")).unwrap();
        write_fmu::<TestVersion>(&desc(), &lib, &docs, &dir.join("b.fmu")).unwrap();
        assert_eq!(
            fs::read(dir.join("a.fmu")).unwrap(),
            fs::read(dir.join("b.fmu")).unwrap()
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn an_invalid_description_or_missing_library_writes_nothing() {
        let dir = temp_dir("bad");
        let docs = FmuDocs {
            intro_html: "",
            about_html: "",
            resources: &[],
        };
        let out = dir.join("x.fmu");
        let err =
            write_fmu::<TestVersion>(&desc(), &dir.join("missing.so"), &docs, &out).unwrap_err();
        assert!(err.to_string().contains("missing.so"), "{err}");
        let lib = dir.join("lib.so");
        fs::write(&lib, b"x").unwrap();
        let mut bad = desc();
        bad.variables[0].unit = Some("cubit");
        let err = write_fmu::<TestVersion>(&bad, &lib, &docs, &out).unwrap_err();
        assert!(err.to_string().contains("unknown unit"), "{err}");
        assert!(!out.exists());
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn cdylib_name_matches_cargo() {
        assert_eq!(
            cdylib_file_name(),
            format!(
                "{}spacerobot_fmu{}",
                std::env::consts::DLL_PREFIX,
                std::env::consts::DLL_SUFFIX
            )
        );
    }
}
