## The manager's People page: /people (the logins, adding a person, the API tokens and the
## audit trail), and the audit trail as the import and plan pages show theirs. English only
## for now.

## The logins.
people-title = People
# After "Added team leader <login>." (the sentence before the login comes from the server).
people-created-password = Their password — shown only now, give it to them:
people-created-hint = They can change it after logging in (their login at the top of every page).
people-logins = Logins
# After the login and role of the person looking at the page.
people-you = (you)
# { $since } is when the login was disabled: 2026-05-04 21:03 UTC.
people-disabled-since = disabled { $since }
# { $when } is a time, 2026-05-04 21:03 UTC, or "never".
people-last-login = Last signed in: { $when }
people-team-leader = Team leader name
# The button that links a team leader's login to the name the plans use.
people-link = Link
people-language = Language
# The language choice that leaves it to the person's browser.
people-browser-language = Their browser's
people-set = Set
# { $login } is the person's login, in the buttons' labels for screen readers.
people-new-password-for = A new password for { $login }
people-new-password = New password
people-disable-login = Disable the login { $login }
people-disable = Disable
people-enable-login = Enable the login { $login } again
people-enable = Enable again

## Adding a person.
people-add-heading = Add a person
people-login = Login
people-login-hint = Letters, digits and . _ @ -; a password is made for them and shown once.
people-role = Role
people-role-team-leader = Team leader — sees their own team's published plans
people-role-manager = Manager — everything
people-team-leader-new = Team leader name (team leaders only)
people-team-hint = As the farm's files and the plans write it.
people-language-hint = Of their pages and their team's printed sheet; they can change it on their page.
people-add = Add

## API tokens.
people-tokens-heading = API tokens
# Followed by an example command (curl …) and a full stop.
people-tokens-for = For the packhouse's nightly push, e.g.
people-tokens-kept = A token acts for the manager who made it; only its hash is kept.
# Followed by the token itself.
people-new-token = New token — shown only now, copy it:
people-tokens-table = API tokens
people-col-name = Name
# The column of the login a token acts for.
people-col-for = For
people-col-made = Made
people-col-last-used = Last used
people-revoke = Revoke
# { $name } is the token's name, in the button's label for screen readers.
people-revoke-token = Revoke the token { $name }
people-token-name = Name of a new token
# An example of a token's name, shown in the empty field.
people-token-placeholder = packhouse-nightly
people-create-token = Create a token

## The audit trail.
people-audit-heading = Audit trail
# Followed by "cli:" (as code) and people-audit-hint-end.
people-audit-hint = Who imported, planned, moved, published, changed levels and managed logins; the command line is
people-audit-hint-end = and the server's user.
people-audit-pages = Audit pages
people-newest-events = Newest events
people-older-events = Older events
# The audit trail of a page (people, an import, a plan) when it is empty.
people-audit-none = Nothing recorded yet.
