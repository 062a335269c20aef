//! The application's error type, mapped once to HTTP responses (in `web`) and to CLI exit
//! codes (in `cli`).

/// Everything that can go wrong above the domain layer.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The database refused or failed a query: sqlx's error, held opaque so that only `db`
    /// names sqlx (`db` converts it).
    #[error("database error: {0}")]
    Database(Box<dyn std::error::Error + Send + Sync>),
    /// A migration could not be applied (sqlx's migration error, held the same way).
    #[error("database migration failed: {0}")]
    Migrate(Box<dyn std::error::Error + Send + Sync>),
    /// Stored data the application cannot read (an unknown status, method or fruit, JSON that
    /// does not parse): a fault of the store, not of the request — a server error, logged.
    #[error("stored data is unreadable: {0}")]
    Corrupt(String),
    /// The database URL names a backend we do not speak.
    #[error("unsupported database URL {0:?}: use sqlite://FILE or postgres://…")]
    UnsupportedDatabase(String),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file concerned.
        path: String,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// A page template failed to render.
    #[error("template error: {0}")]
    Template(#[from] askama::Error),
    /// Bad input from the user, with a message meant for them.
    #[error("{0}")]
    Invalid(String),
    /// The request is sound but the stored state forbids it (a published or superseded plan
    /// cannot be edited), with a message meant for the user.
    #[error("{0}")]
    Conflict(String),
}

/// Shorthand for results carrying [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl AsRef<std::path::Path>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.as_ref().display().to_string(),
            source,
        }
    }
}
