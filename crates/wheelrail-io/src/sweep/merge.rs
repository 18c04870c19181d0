//! Sweeps: merging.

use std::path::{Path, PathBuf};

use super::*;
use crate::write::AtomicFile;

/// What [`merge`] wrote; its [`Display`](std::fmt::Display) is the one-line summary the
/// command line prints: `merged 60 cases (30 chunks, 264000 rows) from DIR into DIR/sweep.csv`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MergeSummary {
    /// The directories merged.
    pub dirs: Vec<PathBuf>,
    /// The merged file.
    pub out: PathBuf,
    /// Cases in the sweep.
    pub cases: usize,
    /// Chunks joined.
    pub chunks: usize,
    /// Data rows written (header excluded).
    pub rows: usize,
}

/// Read the manifests of `dirs` (all the same sweep) and find a complete file for
/// every chunk; error listing the missing chunks otherwise.
pub(super) fn gather<P: AsRef<Path>>(dirs: &[P]) -> Result<(Manifest, Vec<PathBuf>), SweepError> {
    let Some(first) = dirs.first() else {
        return Err(SweepError::Invalid(
            "merge needs at least one sweep directory".into(),
        ));
    };
    let first = first.as_ref();
    let manifest = sweep_dir_manifest(first)?;
    manifest.plan.validate()?;
    for d in &dirs[1..] {
        let d = d.as_ref();
        let m = sweep_dir_manifest(d)?;
        if m.fingerprint != manifest.fingerprint {
            return Err(SweepError::MergeMismatch {
                dir: d.to_path_buf(),
                first: first.to_path_buf(),
                found: m.fingerprint.clone(),
                expected: manifest.fingerprint.clone(),
                differs: differences(&m, &manifest),
            });
        }
    }
    let plan = &manifest.plan;
    let fp = manifest.fingerprint.as_str();
    let found: Vec<Option<PathBuf>> = (0..plan.n_chunks())
        .map(|c| {
            dirs.iter()
                .map(|d| d.as_ref())
                .find(|d| chunk_status(d, plan, fp, c) == ChunkStatus::Complete)
                .map(|d| chunk_path(d, c))
        })
        .collect();
    let missing: Vec<usize> = found
        .iter()
        .enumerate()
        .filter(|(_, p)| p.is_none())
        .map(|(c, _)| c)
        .collect();
    if !missing.is_empty() {
        return Err(SweepError::Missing {
            total: plan.n_chunks(),
            chunks: missing,
            dirs: display_dirs(dirs),
        });
    }
    Ok((manifest, found.into_iter().flatten().collect()))
}

impl std::fmt::Display for MergeSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n =
            |k: usize, one: &str, many: &str| format!("{k} {}", if k == 1 { one } else { many });
        write!(
            f,
            "merged {} ({}, {}) from {} into {}",
            n(self.cases, "case", "cases"),
            n(self.chunks, "chunk", "chunks"),
            n(self.rows, "row", "rows"),
            display_dirs(&self.dirs),
            self.out.display()
        )
    }
}

/// Read chunk `c` again and return its data lines (checked once more).
pub(super) fn chunk_data(path: &Path, c: usize, m: &Manifest) -> Result<String, SweepError> {
    let text = std::fs::read_to_string(path).map_err(io_err("read", path))?;
    match check_chunk(&text, c, &m.plan, &m.fingerprint) {
        Ok(data) => Ok(data.to_string()),
        Err(why) => Err(SweepError::Invalid(format!(
            "{} changed during the merge: {why}",
            path.display()
        ))),
    }
}

/// Write the manifest beside a merged output (`OUT` with extension `.json`) unless that
/// file already is this sweep's manifest.
pub(super) fn manifest_beside(out: &Path, m: &Manifest) -> Result<(), SweepError> {
    let meta = out.with_extension("json");
    if meta == out {
        return Ok(());
    }
    if let Ok(text) = std::fs::read_to_string(&meta) {
        if let Ok(old) = serde_json::from_str::<Manifest>(&text) {
            if old.fingerprint == m.fingerprint {
                return Ok(());
            }
        }
    }
    write_file_atomic(&meta, m.to_json().as_bytes())
}

/// Join the chunks of a sweep into one tidy CSV at `out` (header once, rows in case
/// order), written atomically. `dirs` are one or more directories holding the same
/// sweep (e.g. the shards' directories); each chunk is taken from the first directory
/// holding a complete copy. Errors list the missing chunk indices. The manifest is
/// also written beside `out` (same name, `.json`) unless it is already there.
pub fn merge<P: AsRef<Path>>(dirs: &[P], out: &Path) -> Result<MergeSummary, SweepError> {
    let (m, paths) = gather(dirs)?;
    let mut file = AtomicFile::create(out)?;
    file.write_bytes(m.plan.csv_header().as_bytes())?;
    let mut rows = 0;
    for (c, p) in paths.iter().enumerate() {
        let data = chunk_data(p, c, &m)?;
        rows += data.lines().count();
        file.write_bytes(data.as_bytes())?;
    }
    file.commit()?;
    manifest_beside(out, &m)?;
    Ok(MergeSummary {
        dirs: dirs.iter().map(|d| d.as_ref().to_path_buf()).collect(),
        out: out.to_path_buf(),
        cases: m.cases,
        chunks: paths.len(),
        rows,
    })
}

/// [`merge`] of one directory into `DIR/sweep.csv`.
pub fn merge_dir(dir: &Path) -> Result<MergeSummary, SweepError> {
    merge(&[dir], &dir.join(MERGED_CSV))
}

/// Join the chunks of a sweep into one Parquet file at `out` (one row group per chunk,
/// snappy compression), written atomically. Columns as in the CSV, typed: `case`
/// UInt64; a varied key Float64, Int64 or Utf8 by its schema type; `frequency_hz`,
/// `re`, `im`, `magnitude`, `phase_deg` Float64; `quantity` Utf8. The manifest is also
/// written beside `out` (same name, `.json`) unless it is already there.
#[cfg(feature = "parquet")]
pub fn merge_parquet<P: AsRef<Path>>(dirs: &[P], out: &Path) -> Result<MergeSummary, SweepError> {
    parquet_out::merge_parquet(dirs, out)
}

#[cfg(feature = "parquet")]
mod parquet_out {
    use super::*;
    use arrow_array::builder::{Float64Builder, Int64Builder, StringBuilder, UInt64Builder};
    use arrow_array::{ArrayRef, RecordBatch};
    use arrow_schema::{DataType, Field, Schema};
    use std::sync::Arc;

    enum Col {
        U(UInt64Builder),
        I(Int64Builder),
        F(Float64Builder),
        S(StringBuilder),
    }

    impl Col {
        fn push(&mut self, text: &str) -> Result<(), String> {
            match self {
                Col::U(b) => b.append_value(text.parse().map_err(|_| text.to_string())?),
                Col::I(b) => b.append_value(text.parse().map_err(|_| text.to_string())?),
                Col::F(b) => b.append_value(text.parse().map_err(|_| text.to_string())?),
                Col::S(b) => b.append_value(text),
            }
            Ok(())
        }
        fn finish(&mut self) -> ArrayRef {
            match self {
                Col::U(b) => Arc::new(b.finish()),
                Col::I(b) => Arc::new(b.finish()),
                Col::F(b) => Arc::new(b.finish()),
                Col::S(b) => Arc::new(b.finish()),
            }
        }
    }

    fn types(plan: &SweepPlan) -> Vec<DataType> {
        let mut t = vec![DataType::UInt64];
        for v in &plan.varies {
            t.push(match spec::find(&v.key).map(|p| p.kind) {
                Some(Kind::Float { .. }) => DataType::Float64,
                Some(Kind::Int { .. }) => DataType::Int64,
                _ => DataType::Utf8,
            });
        }
        t.extend([
            DataType::Float64,
            DataType::Utf8,
            DataType::Float64,
            DataType::Float64,
            DataType::Float64,
            DataType::Float64,
        ]);
        t
    }

    fn builders(types: &[DataType]) -> Vec<Col> {
        types
            .iter()
            .map(|t| match t {
                DataType::UInt64 => Col::U(UInt64Builder::new()),
                DataType::Int64 => Col::I(Int64Builder::new()),
                DataType::Float64 => Col::F(Float64Builder::new()),
                _ => Col::S(StringBuilder::new()),
            })
            .collect()
    }

    pub(super) fn merge_parquet<P: AsRef<Path>>(
        dirs: &[P],
        out: &Path,
    ) -> Result<MergeSummary, SweepError> {
        let (m, paths) = gather(dirs)?;
        let types = types(&m.plan);
        let fields: Vec<Field> = m
            .columns
            .iter()
            .zip(&types)
            .map(|(name, t)| Field::new(name, t.clone(), false))
            .collect();
        let schema = Arc::new(Schema::new(fields));
        let pq = |e: parquet::errors::ParquetError| {
            SweepError::Invalid(format!("{}: Parquet: {e}", out.display()))
        };
        let props = parquet::file::properties::WriterProperties::builder()
            .set_compression(parquet::basic::Compression::SNAPPY)
            .build();
        let mut file = AtomicFile::create(out)?;
        let mut writer =
            parquet::arrow::ArrowWriter::try_new(&mut file, schema.clone(), Some(props))
                .map_err(pq)?;
        let mut rows = 0;
        for (c, p) in paths.iter().enumerate() {
            let data = chunk_data(p, c, &m)?;
            let mut cols = builders(&types);
            for line in data.lines() {
                let fields = split_csv_line(line);
                if fields.len() != cols.len() {
                    return Err(SweepError::Invalid(format!(
                        "{}: a line has {} fields, expected {}",
                        p.display(),
                        fields.len(),
                        cols.len()
                    )));
                }
                for (col, f) in cols.iter_mut().zip(&fields) {
                    col.push(f).map_err(|t| {
                        SweepError::Invalid(format!("{}: bad value `{t}`", p.display()))
                    })?;
                }
                rows += 1;
            }
            let arrays: Vec<ArrayRef> = cols.iter_mut().map(Col::finish).collect();
            let batch = RecordBatch::try_new(schema.clone(), arrays)
                .map_err(|e| SweepError::Invalid(format!("{}: Arrow: {e}", out.display())))?;
            writer.write(&batch).map_err(pq)?;
            writer.flush().map_err(pq)?;
        }
        writer.close().map_err(pq)?;
        file.commit()?;
        manifest_beside(out, &m)?;
        Ok(MergeSummary {
            dirs: dirs.iter().map(|d| d.as_ref().to_path_buf()).collect(),
            out: out.to_path_buf(),
            cases: m.cases,
            chunks: paths.len(),
            rows,
        })
    }
}
