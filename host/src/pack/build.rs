//! Building unit crates: `cargo build [--release] -p <crate>…` as a subprocess, in the
//! workspace, reading the paths of the cdylibs from cargo's JSON messages
//! (`--message-format=json-render-diagnostics`: diagnostics stay human-readable on stderr).

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Command, Stdio};

use super::{PackError, PackOptions};

/// The package name in a cargo package id: `path+file:///…/fmu-dem#0.1.0`,
/// `path+file:///…/dir#name@0.1.0`, or the old `name 0.1.0 (path+file:///…)`.
fn package_name(id: &str) -> Option<String> {
    if let Some((name, _)) = id.split_once(' ') {
        return Some(name.to_owned());
    }
    let (url, frag) = id.rsplit_once('#')?;
    match frag.split_once('@') {
        Some((name, _)) => Some(name.to_owned()),
        None => url.trim_end_matches('/').rsplit('/').next().map(str::to_owned),
    }
}

/// Builds the crates and returns each one's cdylib.
pub fn build_units(crates: &[&str], opts: &PackOptions) -> Result<BTreeMap<String, PathBuf>, PackError> {
    let mut cmd = Command::new(&opts.cargo);
    cmd.arg("build").arg("--manifest-path").arg(opts.workspace.join("Cargo.toml"));
    if opts.release {
        cmd.arg("--release");
    }
    for c in crates {
        cmd.arg("-p").arg(c);
    }
    cmd.arg("--message-format=json-render-diagnostics");
    if let Some(t) = &opts.target_dir {
        cmd.arg("--target-dir").arg(t);
    }
    if opts.quiet {
        cmd.arg("--quiet").stderr(Stdio::piped());
    } else {
        cmd.stderr(Stdio::inherit());
    }
    cmd.stdout(Stdio::piped()).stdin(Stdio::null());
    let line = format!("{cmd:?}");
    let fail = |message: String| PackError::Cargo { command: line.clone(), message };
    let mut child = cmd.spawn().map_err(|e| fail(format!("cannot start: {e}")))?;
    // Read stderr on a thread so neither pipe can fill up and block cargo.
    let stderr = child.stderr.take().map(|mut e| {
        std::thread::spawn(move || {
            let mut s = String::new();
            let _ = std::io::Read::read_to_string(&mut e, &mut s);
            s
        })
    });
    let mut libs = BTreeMap::new();
    let stdout = child.stdout.take().expect("piped");
    for l in BufReader::new(stdout).lines() {
        let Ok(l) = l else { break };
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(&l) else {
            continue;
        };
        if msg["reason"] != "compiler-artifact" {
            continue;
        }
        let kinds = msg["target"]["kind"].as_array().cloned().unwrap_or_default();
        if !kinds.iter().any(|k| k == "cdylib") {
            continue;
        }
        let Some(name) = msg["package_id"].as_str().and_then(package_name) else {
            continue;
        };
        if let Some(so) =
            msg["filenames"].as_array().into_iter().flatten().filter_map(|f| f.as_str()).find(|f| f.ends_with(".so"))
        {
            libs.insert(name, PathBuf::from(so));
        }
    }
    let status = child.wait().map_err(|e| fail(format!("cannot wait: {e}")))?;
    let captured = stderr.and_then(|h| h.join().ok()).unwrap_or_default();
    if !status.success() {
        let detail = if opts.quiet {
            let tail: Vec<&str> = captured.lines().rev().take(40).collect::<Vec<_>>().into_iter().rev().collect();
            format!("failed ({status}):\n{}", tail.join("\n"))
        } else {
            format!("failed ({status}); cargo's messages are above")
        };
        return Err(fail(detail));
    }
    let mut out = BTreeMap::new();
    for c in crates {
        match libs.remove(*c) {
            Some(p) => {
                out.insert((*c).to_owned(), p);
            }
            None => return Err(PackError::NoLibrary { krate: (*c).to_owned() }),
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::package_name;

    #[test]
    fn package_ids_of_every_cargo_format() {
        assert_eq!(package_name("path+file:///work/main/fmu-dem#0.1.0").as_deref(), Some("fmu-dem"));
        assert_eq!(package_name("path+file:///work/x/unit#counter-unit@0.1.0").as_deref(), Some("counter-unit"));
        assert_eq!(package_name("fmu-mbd 0.1.0 (path+file:///work/main/fmu-mbd)").as_deref(), Some("fmu-mbd"));
    }
}
