//! A plan's members as a CSV or XLSX download (`crate::export`).

use super::*;

/// A plan's export file, as a download named by the plan's date.
async fn export_file(state: &AppState, plan_id: i64, xlsx: bool) -> Result<Response, WebError> {
    let rows = teams::export_rows(&state.db, plan_id)
        .await?
        .ok_or(WebError::NotFound)?;
    let (bytes, content_type, extension) = if xlsx {
        (
            export::to_xlsx(&rows)?,
            "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet",
            "xlsx",
        )
    } else {
        (export::to_csv(&rows)?, "text/csv; charset=utf-8", "csv")
    };
    let name = match rows.first() {
        Some(row) => format!("plan-{}.{extension}", row.date),
        None => format!("plan-{plan_id}.{extension}"),
    };
    Ok((
        [
            (header::CONTENT_TYPE, content_type.to_owned()),
            (
                header::CONTENT_DISPOSITION,
                format!("attachment; filename=\"{name}\""),
            ),
        ],
        bytes,
    )
        .into_response())
}

pub(super) async fn export_csv(
    State(state): State<AppState>,
    Manager(_): Manager,
    Path(plan_id): Path<i64>,
) -> Result<Response, WebError> {
    export_file(&state, plan_id, false).await
}

pub(super) async fn export_xlsx(
    State(state): State<AppState>,
    Manager(_): Manager,
    Path(plan_id): Path<i64>,
) -> Result<Response, WebError> {
    export_file(&state, plan_id, true).await
}
