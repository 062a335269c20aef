//! `harvest user`: the people who log in to the web app, and their API tokens.

use std::io::BufRead;
use std::process::ExitCode;

use clap::{Args, Subcommand};

use crate::db::Db;
use crate::db::users::{self, Login, NewUser, Role, User};
use crate::error::{Error, Result};

/// Options of `user`.
#[derive(Debug, Args)]
pub struct UserArgs {
    /// What to do.
    #[command(subcommand)]
    pub command: UserCommand,
}

/// The `user` subcommands.
#[derive(Debug, Subcommand)]
pub enum UserCommand {
    /// Create a user; without --password-stdin a password is generated and printed once.
    Add(AddArgs),
    /// Create an API token for a user (for `Authorization: Bearer`); printed once.
    Token(TokenArgs),
    /// List the users, with their last sign-in and whether they are disabled.
    List(ListArgs),
    /// Set a user's password and end all their sessions; without --password-stdin a password
    /// is generated and printed once.
    Password(PasswordArgs),
    /// Disable a login: it can no longer log in, its sessions end and its API tokens are
    /// revoked.
    Disable(DisableArgs),
    /// Enable a disabled login again, with a new password (generated and printed once
    /// without --password-stdin); its old sessions and API tokens stay ended.
    Enable(PasswordArgs),
    /// Set the language a user's pages and printed sheets are in.
    Language(LanguageArgs),
}

/// Options of `user password` and `user enable`.
#[derive(Debug, Args)]
pub struct PasswordArgs {
    /// The user whose password to set.
    #[arg(long)]
    pub login: String,
    /// Read the new password from the first line of standard input instead of generating one.
    #[arg(long)]
    pub password_stdin: bool,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Options of `user disable`.
#[derive(Debug, Args)]
pub struct DisableArgs {
    /// The login to disable.
    #[arg(long)]
    pub login: String,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Options of `user add`.
#[derive(Debug, Args)]
pub struct AddArgs {
    /// The login name (letters, digits and . _ @ -; stored in lower case).
    #[arg(long)]
    pub login: String,
    /// `manager` (everything) or `team_leader` (their own team's published plans).
    #[arg(long, value_parser = parse_role)]
    pub role: Role,
    /// For a team leader: their name as the farm's files write it (the TeamLeader column).
    #[arg(long, value_name = "NAME")]
    pub team_leader: Option<String>,
    /// The language of their pages and printed sheets, as the code of a folder of locales/
    /// (en, ru, uk, ro, bg, pl, ne, es); without it, their browser's.
    #[arg(long, value_name = "CODE")]
    pub language: Option<String>,
    /// Read the password from the first line of standard input instead of generating one.
    #[arg(long)]
    pub password_stdin: bool,
}

/// Options of `user language`.
#[derive(Debug, Args)]
pub struct LanguageArgs {
    /// The user whose language to set.
    #[arg(long)]
    pub login: String,
    /// The code of a folder of locales/ (en, ru, uk, ro, bg, pl, ne, es); without it, their
    /// browser's language again.
    #[arg(long, value_name = "CODE")]
    pub language: Option<String>,
}

/// Options of `user token`.
#[derive(Debug, Args)]
pub struct TokenArgs {
    /// The user the token acts for.
    #[arg(long)]
    pub login: String,
    /// A name saying where the token is used, e.g. `packhouse-nightly`.
    #[arg(long)]
    pub name: String,
}

/// Options of `user list`.
#[derive(Debug, Args)]
pub struct ListArgs {
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

fn parse_role(text: &str) -> std::result::Result<Role, String> {
    Role::parse(text).ok_or_else(|| format!("'{text}' is not a role: manager or team_leader"))
}

/// Runs a `user` subcommand.
pub(super) async fn run(database_url: &str, args: UserArgs) -> Result<ExitCode> {
    match args.command {
        UserCommand::Add(args) => {
            let login = Login::parse(&args.login)?;
            let password = if args.password_stdin {
                Some(read_password_line()?)
            } else {
                None
            };
            let db = super::connect(database_url).await?;
            let new = NewUser {
                login: &login,
                role: args.role,
                team_leader: args.team_leader.as_deref(),
                language: args.language.as_deref(),
            };
            let created = add(&db, new, password).await;
            db.close().await;
            let (user, generated) = created?;
            print_created(&user, generated.as_deref());
        }
        UserCommand::Language(args) => {
            let login = Login::parse(&args.login)?;
            let db = super::connect(database_url).await?;
            let set =
                users::set_language(&db, &login, args.language.as_deref(), &super::cli_actor())
                    .await;
            db.close().await;
            let user = set?;
            let language = match user.language.as_deref().and_then(crate::i18n::Lang::find) {
                Some(lang) => format!("{} ({})", lang.name(), lang.code()),
                None => "their browser's language".to_owned(),
            };
            outln!("{} sees their pages in {language}.", user.login);
        }
        UserCommand::Token(args) => {
            let login = Login::parse(&args.login)?;
            let db = super::connect(database_url).await?;
            let token = token(&db, &login, &args.name).await;
            db.close().await;
            eprintln!(
                "API token {:?} for {} (shown once; only its hash is stored):",
                args.name.trim(),
                login.as_str()
            );
            outln!("{}", token?);
        }
        UserCommand::Password(args) => {
            let login = Login::parse(&args.login)?;
            let password = password_arg(&args)?;
            let db = super::connect(database_url).await?;
            let changed = set_password(&db, &login, password).await;
            db.close().await;
            let (ended, generated) = changed?;
            if args.json {
                outln!(
                    "{}",
                    serde_json::json!({
                        "login": login.as_str(),
                        "sessions_ended": ended,
                        "password": generated,
                    })
                );
            } else {
                outln!(
                    "Changed the password of {}; {ended} session(s) ended.",
                    login.as_str()
                );
                if let Some(password) = generated {
                    outln!("Password (shown once): {password}");
                }
            }
        }
        UserCommand::Disable(args) => {
            let login = Login::parse(&args.login)?;
            let db = super::connect(database_url).await?;
            let disabled =
                users::disable_user(&db, &login, crate::db::now().unix_s(), &super::cli_actor())
                    .await;
            db.close().await;
            let user = disabled?;
            if args.json {
                outln!(
                    "{}",
                    serde_json::json!({ "login": user.login, "disabled": true })
                );
            } else {
                outln!(
                    "Disabled {}: logged out everywhere, API tokens revoked.",
                    user.login
                );
            }
        }
        UserCommand::Enable(args) => {
            let login = Login::parse(&args.login)?;
            let password = password_arg(&args)?;
            let generated = password.is_none();
            let password = password.unwrap_or_else(users::generate_password);
            let hash = users::hash_password(&password)?;
            let db = super::connect(database_url).await?;
            let enabled = users::enable_user(&db, &login, &hash, &super::cli_actor()).await;
            db.close().await;
            let user = enabled?;
            let generated = generated.then_some(password);
            if args.json {
                outln!(
                    "{}",
                    serde_json::json!({ "login": user.login, "disabled": false, "password": generated })
                );
            } else {
                outln!("Enabled {} again, with a new password.", user.login);
                if let Some(password) = generated {
                    outln!("Password (shown once): {password}");
                }
            }
        }
        UserCommand::List(args) => {
            let db = super::connect(database_url).await?;
            let listing = users::list_users(&db).await;
            db.close().await;
            let listing = listing?;
            if args.json {
                outln!("{}", serde_json::json!({ "users": listing }));
            } else if listing.is_empty() {
                outln!("No users yet; create one with `harvest user add`.");
            } else {
                for entry in listing {
                    let team = entry
                        .user
                        .team_leader
                        .map(|name| format!(" ({name})"))
                        .unwrap_or_default();
                    let last = entry.last_login_at.map_or_else(
                        || "never signed in".to_owned(),
                        |at| format!("last signed in {}", crate::format::unix_instant(at)),
                    );
                    let disabled = if entry.disabled_at.is_some() {
                        "  DISABLED"
                    } else {
                        ""
                    };
                    outln!(
                        "{}  {}{team}  {} API tokens  {last}{disabled}",
                        entry.user.login,
                        entry.user.role.as_str(),
                        entry.api_tokens
                    );
                }
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// Creates a user with `password`, or with a generated one, which is returned.
pub(super) async fn add(
    db: &Db,
    new: NewUser<'_>,
    password: Option<String>,
) -> Result<(User, Option<String>)> {
    let (password, generated) = match password {
        Some(password) => {
            users::check_password_strength(&password)?;
            (password, false)
        }
        None => (users::generate_password(), true),
    };
    let hash = users::hash_password(&password)?;
    let user = users::create_user(
        db,
        new,
        &hash,
        crate::db::now().unix_s(),
        &super::cli_actor(),
    )
    .await?;
    Ok((user, generated.then_some(password)))
}

/// Prints what `user add` did, with the generated password if there is one.
pub(super) fn print_created(user: &User, generated_password: Option<&str>) {
    let team = user
        .team_leader
        .as_ref()
        .map(|name| format!(" for the team of {name}"))
        .unwrap_or_default();
    let language = user
        .language
        .as_deref()
        .map(|code| format!(", in {code}"))
        .unwrap_or_default();
    outln!(
        "Created {} {}{team}{language}.",
        user.role.as_str(),
        user.login
    );
    if let Some(password) = generated_password {
        outln!("Password (shown once): {password}");
    }
}

async fn token(db: &Db, login: &Login, name: &str) -> Result<String> {
    let (user, _) = users::find_user(db, login).await?.ok_or_else(|| {
        Error::Invalid(format!(
            "there is no user {} (or it is disabled)",
            login.as_str()
        ))
    })?;
    let now = crate::db::now().unix_s();
    users::create_api_token(db, &user, name, now, &super::cli_actor()).await
}

/// Sets the password of `login` to `password`, or to a generated one, which is returned,
/// ending every session of theirs. Returns how many sessions ended.
async fn set_password(
    db: &Db,
    login: &Login,
    password: Option<String>,
) -> Result<(u64, Option<String>)> {
    let generated = password.is_none();
    let password = password.unwrap_or_else(users::generate_password);
    let hash = users::hash_password(&password)?;
    let (_, ended) = users::change_password(db, login, &hash, None, &super::cli_actor()).await?;
    Ok((ended, generated.then_some(password)))
}

/// The password given on standard input (checked), if `--password-stdin` asks for it.
fn password_arg(args: &PasswordArgs) -> Result<Option<String>> {
    if !args.password_stdin {
        return Ok(None);
    }
    let password = read_password_line()?;
    users::check_password_strength(&password)?;
    Ok(Some(password))
}

fn read_password_line() -> Result<String> {
    let mut line = String::new();
    std::io::stdin()
        .lock()
        .read_line(&mut line)
        .map_err(|e| Error::io("standard input", e))?;
    let password = line.trim_end_matches(['\r', '\n']).to_owned();
    if password.is_empty() {
        return Err(Error::Invalid(
            "--password-stdin read an empty line; give the password on standard input".into(),
        ));
    }
    Ok(password)
}
