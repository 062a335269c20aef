//! Two `harvest serve` processes on one database, as a farm group runs them behind a proxy:
//! each server has its own pool, background jobs and in-memory caches, and shares only the
//! database.

use harvest::db::Db;
use harvest::web::WebConfig;

use crate::util::TestDb;
use crate::web::TestApp;

/// Two servers on `test`'s database, each on a pool of its own.
pub async fn two_servers(test: &TestDb) -> [TestApp; 2] {
    [server(test).await, server(test).await]
}

/// One more server on `test`'s database, on a pool of its own.
pub async fn server(test: &TestDb) -> TestApp {
    let db = Db::open(&test.url).await.expect("a server's own pool");
    TestApp::serve(db, WebConfig::default()).await
}
