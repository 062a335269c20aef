//! The manager's Imports page (upload several files, a report per file, the history) and
//! `POST /api/v1/imports` for the packhouse's nightly push, which answers with the same
//! JSON as `harvest import --json`.
//!
//! An upload is read whole (up to the configured limit) before anything is imported, so an
//! oversized request is refused with 413 and stores nothing. The import itself runs on a
//! blocking thread, one at a time: the readers are synchronous, and SQLite has one writer.
//! Re-uploading a file is harmless: the same bytes are answered `already_imported`.
//! "Check first" (`dry_run`, also `?dry_run=1` on the API) reads and reports everything —
//! the header row, encoding, date forms, weight unit and rejects — and stores nothing.

use askama::Template;
use axum::body::Bytes;
use axum::extract::multipart::MultipartError;
use axum::extract::{FromRequest, Multipart, Path, Query, Request, State};
use axum::http::{HeaderMap, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use importers::{Kind, ReadOptions, TextEncoding};
use serde::Deserialize;

use super::auth::{ApiManager, Manager};
use super::error::{ApiError, WebError, capitalise};
use super::{AppState, render};
use crate::db::Db;
use crate::db::imports::{self, ImportRecord, ImportSummary, StoredReject};
use crate::db::users::User;
use crate::error::Error;
use crate::i18n::Lang;
use crate::import::{FileReport, ImportOptions, import_bytes, read_as_lines, rebuild_model_after};

/// Rejected rows listed per file in an upload's report; the import's own page lists more.
const REJECTS_IN_REPORT: usize = 100;

/// Rejected rows listed on an import's page.
const REJECTS_ON_PAGE: i64 = 5000;

/// Imports a page of the history lists; "Older imports" shows the next page.
const HISTORY_PAGE: i64 = 25;

/// Imports `GET /api/v1/imports` lists.
const API_HISTORY_LENGTH: i64 = 50;

/// The pages and reads, under the small body limit.
pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/imports", get(page))
        .route("/imports/{id}", get(import_page))
        .route("/api/v1/imports", get(api_history))
}

/// The uploads, under the upload limit and the longer timeout.
pub(super) fn upload_router() -> Router<AppState> {
    Router::new()
        .route("/imports", post(upload))
        .route("/api/v1/imports", post(api_import))
}

/// A file taken from a request.
struct UploadedFile {
    name: String,
    bytes: Bytes,
}

/// What an upload asked for.
#[derive(Default)]
struct Upload {
    files: Vec<UploadedFile>,
    kind: Option<Kind>,
    kind_text: String,
    kind_error: Option<String>,
    encoding: Option<TextEncoding>,
    encoding_text: String,
    encoding_error: Option<String>,
    replace: bool,
    dry_run: bool,
}

impl Upload {
    fn set_kind(&mut self, text: &str) {
        let text = text.trim();
        self.kind_text = text.to_owned();
        if text.is_empty() || text == "auto" {
            self.kind = None;
        } else if let Some(kind) = Kind::parse(text) {
            self.kind = Some(kind);
        } else {
            self.kind_error = Some(format!(
                "'{text}' is not a kind: check_ins, yield_estimates, workers, fields or timesheets"
            ));
        }
    }

    fn set_encoding(&mut self, text: &str) {
        let text = text.trim();
        self.encoding_text = text.to_owned();
        if text.is_empty() || text == "auto" {
            self.encoding = None;
        } else {
            match text.parse::<TextEncoding>() {
                Ok(encoding) => self.encoding = Some(encoding),
                Err(unknown) => self.encoding_error = Some(capitalise(&unknown.to_string())),
            }
        }
    }

    /// The first problem with the options asked for.
    fn option_error(&self) -> Option<&String> {
        self.kind_error.as_ref().or(self.encoding_error.as_ref())
    }

    fn options(&self, actor: &str) -> ImportOptions {
        ImportOptions {
            read: ReadOptions {
                kind: self.kind,
                encoding: self.encoding,
                ..ReadOptions::default()
            },
            replace: self.replace,
            dry_run: self.dry_run,
            actor: actor.to_owned(),
        }
    }
}

/// Reads a multipart form: every part with a file name is a file (an empty part with an
/// empty name is a file input left blank); `kind`, `encoding`, `replace` and `dry_run` (the
/// "Check first" button) are options.
async fn read_multipart(mut multipart: Multipart, limit_bytes: usize) -> Result<Upload, WebError> {
    let too_large = |error: MultipartError| {
        if error.status() == StatusCode::PAYLOAD_TOO_LARGE {
            WebError::TooLarge { limit_bytes }
        } else {
            WebError::App(Error::Invalid(format!(
                "the upload could not be read: {error}"
            )))
        }
    };
    let mut upload = Upload::default();
    while let Some(field) = multipart.next_field().await.map_err(too_large)? {
        let file_name = field.file_name().map(base_name);
        let name = field.name().unwrap_or_default().to_owned();
        let bytes = field.bytes().await.map_err(too_large)?;
        match (file_name, name.as_str()) {
            (Some(file), _) if file.is_empty() && bytes.is_empty() => {}
            (Some(file), _) => upload.files.push(UploadedFile {
                name: if file.is_empty() {
                    "upload".into()
                } else {
                    file
                },
                bytes,
            }),
            (None, "kind") => upload.set_kind(&String::from_utf8_lossy(&bytes)),
            (None, "encoding") => upload.set_encoding(&String::from_utf8_lossy(&bytes)),
            (None, "replace") => upload.replace = truthy(&String::from_utf8_lossy(&bytes)),
            (None, "dry_run") => upload.dry_run = truthy(&String::from_utf8_lossy(&bytes)),
            (None, _) => {}
        }
    }
    Ok(upload)
}

/// An upload's file name as stored: the last part of the path a browser or script may send,
/// without control characters (a NUL in a multipart name would otherwise reach the database,
/// which PostgreSQL refuses), at most 255 characters.
fn base_name(name: &str) -> String {
    name.rsplit(['/', '\\'])
        .next()
        .unwrap_or(name)
        .chars()
        .filter(|c| !c.is_control())
        .take(255)
        .collect::<String>()
        .trim()
        .to_owned()
}

fn truthy(text: &str) -> bool {
    matches!(
        text.trim().to_ascii_lowercase().as_str(),
        "on" | "true" | "1" | "yes"
    )
}

/// Imports the files one after another on a blocking thread, holding the import slot, so
/// that the async workers keep serving pages meanwhile. The work goes on even when the client
/// goes away, so a file is never left half-considered.
async fn import_all(
    state: &AppState,
    files: Vec<UploadedFile>,
    options: ImportOptions,
) -> Result<Vec<FileReport>, WebError> {
    let slot = state
        .import_slot
        .clone()
        .acquire_owned()
        .await
        .map_err(|_| WebError::App(Error::Invalid("the server is shutting down".into())))?;
    let db = state.db.clone();
    let runtime = tokio::runtime::Handle::current();
    let reports = tokio::task::spawn_blocking(move || {
        let _slot = slot;
        runtime.block_on(async {
            let mut reports = Vec::with_capacity(files.len());
            for file in files {
                let outcome = import_bytes(&db, &file.name, Vec::from(file.bytes), &options).await;
                let report = FileReport::new(file.name, outcome);
                if let FileReport::Failed { file, error } = &report {
                    tracing::warn!(file, error, "file not imported");
                }
                reports.push(report);
            }
            rebuild_model_after(&db, &reports, &options).await?;
            Ok::<_, Error>(reports)
        })
    })
    .await??;
    Ok(reports)
}

impl ImportRecord {
    /// When it started, as a person reads it: `2026-05-04 21:03:11 UTC`.
    fn started(&self) -> String {
        crate::format::instant_s(&self.started_at)
    }
}

/// One file's report as the page shows it.
struct ReportView {
    file: String,
    error: Option<String>,
    /// What was stored (`None` when the file failed: `error` says why).
    summary: Option<ImportSummary>,
    more_rejects: usize,
    /// How the file was read, one fact a line: all of it for a check, what needs a look
    /// (a skipped title, an assumed encoding) for an import.
    read_as: Vec<String>,
    dry_run: bool,
}

impl ReportView {
    fn new(report: FileReport, dry_run: bool) -> Self {
        match report {
            FileReport::Imported(summary) => {
                let mut summary = *summary;
                let more_rejects = summary.rejects.len().saturating_sub(REJECTS_IN_REPORT);
                summary.rejects.truncate(REJECTS_IN_REPORT);
                let read_as = read_as_lines(&summary, dry_run);
                ReportView {
                    file: summary.file.clone(),
                    error: None,
                    summary: Some(summary),
                    more_rejects,
                    read_as,
                    dry_run,
                }
            }
            FileReport::Failed { file, error } => ReportView {
                file,
                error: Some(error),
                summary: None,
                more_rejects: 0,
                read_as: Vec::new(),
                dry_run,
            },
        }
    }
}

/// One option of a menu of the form (what the files hold, their encoding).
struct Choice {
    value: &'static str,
    label: &'static str,
    selected: bool,
}

impl Choice {
    /// "Detect" (labelled `detect`) then `options` as `(option, value, label)`, with the one
    /// `chosen` marked, or "Detect" when none is.
    fn menu<T: PartialEq + Copy>(
        detect: &'static str,
        options: impl IntoIterator<Item = (T, &'static str, &'static str)>,
        chosen: Option<T>,
    ) -> Vec<Choice> {
        let detect = Choice {
            value: "auto",
            label: detect,
            selected: chosen.is_none(),
        };
        let options = options.into_iter().map(|(option, value, label)| Choice {
            value,
            label,
            selected: chosen == Some(option),
        });
        std::iter::once(detect).chain(options).collect()
    }

    /// "Detect from the headers" and the five kinds, with `selected` (a kind's name) marked.
    fn kinds(selected: &str) -> Vec<Choice> {
        let kinds = Kind::ALL.into_iter().map(|kind| {
            let label = match kind {
                Kind::CheckIns => "Tray check-ins",
                Kind::YieldEstimates => "Yield estimates",
                Kind::Workers => "Worker list",
                Kind::Fields => "Field map",
                Kind::Timesheets => "Timesheets (time clock)",
            };
            (kind, kind.as_str(), label)
        });
        Choice::menu("Detect from the headers", kinds, Kind::parse(selected))
    }

    /// "Detect" and the encodings we read, with `selected` (an encoding's name) marked.
    fn encodings(selected: &str) -> Vec<Choice> {
        let encodings = TextEncoding::ALL.into_iter().map(|encoding| {
            let label = match encoding {
                TextEncoding::Utf8 => "UTF-8",
                TextEncoding::Utf16Le => "UTF-16 little-endian (Excel \"Unicode text\")",
                TextEncoding::Utf16Be => "UTF-16 big-endian",
                TextEncoding::Windows1250 => "Windows-1250 (Central European: Polish, Czech, …)",
                TextEncoding::Windows1251 => "Windows-1251 (Cyrillic: Bulgarian, Ukrainian, …)",
                TextEncoding::Windows1252 => "Windows-1252 (Western European)",
                TextEncoding::Iso8859_2 => "ISO-8859-2 (Latin-2, Central European)",
            };
            (encoding, encoding.as_str(), label)
        });
        let detect = "Detect (UTF-8, else Windows-1252)";
        Choice::menu(detect, encodings, TextEncoding::parse(selected))
    }
}

/// One page of the history, newest first.
struct HistoryPage {
    imports: Vec<ImportRecord>,
    /// Set when this is not the first page.
    newer: bool,
    /// The `before` of the next page, when there are older imports.
    older: Option<i64>,
}

impl HistoryPage {
    /// The imports older than `before` (all, without it), a page of them.
    async fn read(db: &Db, before: Option<i64>) -> Result<HistoryPage, Error> {
        // One more than a page tells whether there is an older page.
        let mut imports = imports::history(db, before, HISTORY_PAGE + 1).await?;
        let older = (imports.len() as i64 > HISTORY_PAGE).then(|| {
            imports.truncate(HISTORY_PAGE as usize);
            imports.last().map_or(0, |import| import.id)
        });
        Ok(HistoryPage {
            imports,
            newer: before.is_some(),
            older,
        })
    }
}

#[derive(Template)]
#[template(path = "imports.html")]
struct ImportsPage {
    signed_in: Option<User>,
    /// English: the manager's pages stay English (their messages: `locales/en/imports.ftl`).
    lang: Lang,
    kind_choices: Vec<Choice>,
    encoding_choices: Vec<Choice>,
    replace: bool,
    files_error: Option<String>,
    kind_error: Option<String>,
    encoding_error: Option<String>,
    reports: Vec<ReportView>,
    dry_run: bool,
    history: HistoryPage,
    limit_mb: usize,
}

impl ImportsPage {
    async fn new(state: &AppState, user: User) -> Result<ImportsPage, WebError> {
        ImportsPage::at(state, user, None).await
    }

    /// The page with the history page of imports older than `before`.
    async fn at(
        state: &AppState,
        user: User,
        before: Option<i64>,
    ) -> Result<ImportsPage, WebError> {
        Ok(ImportsPage {
            signed_in: Some(user),
            lang: Lang::english(),
            kind_choices: Choice::kinds(""),
            encoding_choices: Choice::encodings(""),
            replace: false,
            files_error: None,
            kind_error: None,
            encoding_error: None,
            reports: Vec::new(),
            dry_run: false,
            history: HistoryPage::read(&state.db, before).await?,
            limit_mb: state.config.max_upload_bytes.div_ceil(1 << 20),
        })
    }
}

/// The query of `GET /imports`: `?before=ID` pages the history back.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct PageQuery {
    before: Option<i64>,
}

async fn page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(query): Query<PageQuery>,
) -> Result<Response, WebError> {
    let page = ImportsPage::at(&state, user, query.before).await?;
    Ok(render(&page)?.into_response())
}

async fn upload(
    State(state): State<AppState>,
    Manager(user): Manager,
    multipart: Multipart,
) -> Result<Response, WebError> {
    let upload = read_multipart(multipart, state.config.max_upload_bytes).await?;
    let mut status = StatusCode::OK;
    let mut reports = Vec::new();
    let mut files_error = None;
    if upload.files.is_empty() {
        files_error = Some("Choose at least one file to import.".to_owned());
    }
    let dry_run = upload.dry_run;
    if upload.option_error().is_some() || files_error.is_some() {
        status = StatusCode::BAD_REQUEST;
    } else {
        tracing::info!(
            files = upload.files.len(),
            login = user.login,
            dry_run,
            "upload"
        );
        let options = upload.options(&user.login);
        reports = import_all(&state, upload.files, options).await?;
    }
    let page = ImportsPage {
        kind_choices: Choice::kinds(&upload.kind_text),
        encoding_choices: Choice::encodings(&upload.encoding_text),
        replace: upload.replace,
        files_error,
        kind_error: upload.kind_error,
        encoding_error: upload.encoding_error,
        reports: reports
            .into_iter()
            .map(|report| ReportView::new(report, dry_run))
            .collect(),
        dry_run,
        ..ImportsPage::new(&state, user).await?
    };
    Ok((status, render(&page)?).into_response())
}

#[derive(Template)]
#[template(path = "import.html")]
struct ImportPage {
    signed_in: Option<User>,
    /// English: the manager's pages stay English (their messages: `locales/en/imports.ftl`).
    lang: Lang,
    import: ImportRecord,
    rejects: Vec<StoredReject>,
    events: Vec<super::people::EventView>,
}

async fn import_page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(id): Path<i64>,
) -> Result<Response, WebError> {
    let import = imports::find_import(&state.db, id)
        .await?
        .ok_or(WebError::NotFound)?;
    let rejects = imports::rejects_of(&state.db, id, REJECTS_ON_PAGE).await?;
    let subject = crate::db::audit::import_subject(id);
    let page = ImportPage {
        signed_in: Some(user),
        lang: Lang::english(),
        import,
        rejects,
        events: super::people::events_of(&state.db, &subject).await?,
    };
    Ok(render(&page)?.into_response())
}

async fn api_history(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
) -> Result<Json<Vec<ImportRecord>>, ApiError> {
    Ok(Json(
        imports::history(&state.db, None, API_HISTORY_LENGTH).await?,
    ))
}

/// The query of `POST /api/v1/imports`.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct ApiQuery {
    /// The file's name, for a raw body (or the `X-File-Name` header).
    name: Option<String>,
    /// What the file holds, when detection is not wanted.
    kind: Option<String>,
    /// Replace the stored rows of the dates the file covers.
    replace: Option<String>,
    /// The text encoding of a CSV file, when detection is not wanted.
    encoding: Option<String>,
    /// Read and report, store nothing.
    dry_run: Option<String>,
}

/// `POST /api/v1/imports`: the file as the raw body (named by `?name=` or `X-File-Name`) or
/// as multipart parts. Answers 200 with `{"files": [...]}` when every file was read (rows
/// may have been rejected), 422 with the same document when a file failed as a whole.
async fn api_import(
    State(state): State<AppState>,
    ApiManager(user): ApiManager,
    Query(query): Query<ApiQuery>,
    request: Request,
) -> Result<Response, ApiError> {
    let limit_bytes = state.config.max_upload_bytes;
    let mut upload = if is_multipart(request.headers()) {
        let multipart = Multipart::from_request(request, &state)
            .await
            .map_err(|e| WebError::App(Error::Invalid(e.body_text())))?;
        read_multipart(multipart, limit_bytes).await?
    } else {
        let name = query
            .name
            .clone()
            .or_else(|| header_text(request.headers(), "x-file-name"))
            .map(|name| base_name(&name))
            .filter(|name| !name.is_empty())
            .ok_or_else(|| {
                WebError::App(Error::Invalid(
                    "name the file: ?name=FILE.csv or an X-File-Name header".into(),
                ))
            })?;
        let bytes = Bytes::from_request(request, &state).await.map_err(|e| {
            if e.status() == StatusCode::PAYLOAD_TOO_LARGE {
                WebError::TooLarge { limit_bytes }
            } else {
                WebError::App(Error::Invalid(e.body_text()))
            }
        })?;
        Upload {
            files: vec![UploadedFile { name, bytes }],
            ..Upload::default()
        }
    };
    if let Some(kind) = &query.kind {
        upload.set_kind(kind);
    }
    if let Some(encoding) = &query.encoding {
        upload.set_encoding(encoding);
    }
    if let Some(replace) = &query.replace {
        upload.replace = truthy(replace);
    }
    if let Some(dry_run) = &query.dry_run {
        upload.dry_run = truthy(dry_run);
    }
    if let Some(error) = upload.option_error() {
        return Err(WebError::App(Error::Invalid(error.clone())).into());
    }
    if upload.files.iter().all(|file| file.bytes.is_empty()) {
        return Err(WebError::App(Error::Invalid("the request holds no file".into())).into());
    }
    tracing::info!(files = upload.files.len(), login = user.login, "API import");
    let options = upload.options(&user.login);
    let reports = import_all(&state, upload.files, options).await?;
    let failed = reports
        .iter()
        .any(|report| matches!(report, FileReport::Failed { .. }));
    let status = if failed {
        StatusCode::UNPROCESSABLE_ENTITY
    } else {
        StatusCode::OK
    };
    Ok((status, Json(serde_json::json!({ "files": reports }))).into_response())
}

fn is_multipart(headers: &HeaderMap) -> bool {
    header_text(headers, header::CONTENT_TYPE.as_str()).is_some_and(|value| {
        value
            .to_ascii_lowercase()
            .starts_with("multipart/form-data")
    })
}

fn header_text(headers: &HeaderMap, name: &str) -> Option<String> {
    headers
        .get(name)?
        .to_str()
        .ok()
        .map(|value| value.trim().to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_last_part_of_an_uploaded_path_is_its_name() {
        assert_eq!(base_name("C:\\Users\\farm\\day.csv"), "day.csv");
        assert_eq!(base_name("../../etc/day.csv"), "day.csv");
        assert_eq!(base_name("day.csv"), "day.csv");
        assert_eq!(base_name("da\0y\u{1b}.csv"), "day.csv");
        assert_eq!(base_name(&"a".repeat(1000)).len(), 255);
    }

    #[test]
    fn a_kind_is_read_or_refused_with_the_choices() {
        let mut upload = Upload::default();
        upload.set_kind("yield_estimates");
        assert_eq!(upload.kind, Some(Kind::YieldEstimates));
        upload.set_kind("auto");
        assert_eq!(upload.kind, None);
        upload.set_kind("pineapples");
        assert!(
            upload
                .kind_error
                .as_deref()
                .is_some_and(|e| e.contains("check_ins"))
        );
    }
}
