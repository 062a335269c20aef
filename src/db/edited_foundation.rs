//! Databases made while `0001_foundation.sql` was edited in place keep migrating.
//!
//! Between 14 December 2026 02:51 and the commit that added migration 0008, the file
//! `0001_foundation.sql` of both dialects held two edits (ab33a57 dropped the check-ins'
//! per-worker index, 45a021d made `fields.needs_review` default to TRUE). 0001 is back as it
//! was first applied and 0008 makes those changes, written to end the same whichever 0001 a
//! database ran. A database made from an edited 0001 records that file's checksum, which
//! sqlx would refuse as "previously applied but modified"; [`accept`] rewrites exactly those
//! known checksums to the restored file's before the migrator runs.

use sqlx::migrate::Migrator;

use super::Db;
use crate::error::Result;
use crate::on_pool;

/// SHA-384 (hex) of the edited versions of `0001_foundation.sql` a database may have applied:
/// SQLite after ab33a57, SQLite after 45a021d, PostgreSQL after ab33a57, PostgreSQL after
/// 45a021d.
const EDITED_CHECKSUMS: [&str; 4] = [
    "5d790bfba8445b8a940a2b0d77411b0fafae1566f578726cf3694c2fe9baca7e12e21cb6ec1889b44d7f8345e14617eb",
    "60fb8502b605f2491f014c43d494f30a78bc7af9558eecee154748e5ff450926e08496fc935876148b3d4c2fe083699e",
    "d5e1cb10e58ce30152ef81582dafd85f605568e3e2d37efd3911042c4a2a93852a06d6eb4cec5d851ff343560adba36b",
    "b234c457d55b1c9cc96a912e828c2d7143e4d52a9b778179bf2e22cb8f3e3b40692edad9309002892704a44adb4cf215",
];

/// Records the restored 0001's checksum (from `migrator`) where a database applied an edited
/// one; a database without migrations, or with any other checksum, is left to the migrator.
pub(super) async fn accept(db: &Db, migrator: &Migrator) -> Result<()> {
    let Some(restored) = migrator.iter().find(|m| m.version == 1) else {
        return Ok(());
    };
    let (exists, checksum_hex) = match db {
        Db::Sqlite(pool) => (
            sqlx::query_scalar::<_, i64>(
                "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = '_sqlx_migrations'",
            )
            .fetch_one(pool)
            .await?
                > 0,
            "lower(hex(checksum))",
        ),
        Db::Postgres(pool) => (
            sqlx::query_scalar::<_, bool>("SELECT to_regclass('_sqlx_migrations') IS NOT NULL")
                .fetch_one(pool)
                .await?,
            "encode(checksum, 'hex')",
        ),
    };
    if !exists {
        return Ok(());
    }
    let update = format!(
        "UPDATE _sqlx_migrations SET checksum = $1 WHERE version = 1 AND {checksum_hex} IN ($2, $3, $4, $5)"
    );
    on_pool!(db, pool => {
        let mut query = sqlx::query(sqlx::AssertSqlSafe(update)).bind(restored.checksum.as_ref());
        for edited in EDITED_CHECKSUMS {
            query = query.bind(edited);
        }
        query.execute(pool).await?;
    });
    Ok(())
}
