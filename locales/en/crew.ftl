## Harvest planner's messages in English: the source every other language translates.
## How to add a language: README.md, "The crew's languages". Names, worker ids, field ids and
## h:mm times are arguments ({ $leader }, { $time }): keep them, translate the words around them.

## About the language itself.
# The language's own name for itself, as the language switcher offers it.
language-name = English
# The decimal separator of numbers such as 12.5 kg.
decimal-separator = .

## Dates: "Saturday 6 June 2026".
date = { $weekday } { $day } { $month } { $year }
weekday-1 = Monday
weekday-2 = Tuesday
weekday-3 = Wednesday
weekday-4 = Thursday
weekday-5 = Friday
weekday-6 = Saturday
weekday-7 = Sunday
# The month as it stands in a date (after the day).
month-1 = January
month-2 = February
month-3 = March
month-4 = April
month-5 = May
month-6 = June
month-7 = July
month-8 = August
month-9 = September
month-10 = October
month-11 = November
month-12 = December

## Counts.
count-workers = { $count ->
    [one] { $count } worker
   *[other] { $count } workers
}
count-runners = { $count ->
    [one] { $count } runner
   *[other] { $count } runners
}
count-robots = { $count ->
    [one] { $count } robot
   *[other] { $count } robots
}
duration-seconds = { $count ->
    [one] { $count } second
   *[other] { $count } seconds
}
duration-minutes = { $count ->
    [one] { $count } minute
   *[other] { $count } minutes
}
unit-kg = kg

## The header of every page.
nav-main = Main
nav-overview = Overview
nav-imports = Imports
nav-plan = Plan
nav-workers = Workers
nav-review = Season review
nav-robots = Robots
nav-pay = Pay
nav-settings = Settings
nav-people = People
nav-my-team = My team
log-out = Log out

## The language switcher.
language = Language
language-change = Change

## Logging in.
log-in = Log in
login-name = Login
login-password = Password
login-none = No login yet? A manager adds one on the People page (or with harvest user add).
login-enter-login = Enter a login.
login-invalid = A login has only letters, digits and . _ @ - (at most 64 of them).
login-enter-password = Enter your password.
login-wrong = Wrong login or password.
login-too-many-here = Too many logins from this address; try again in { $wait }.
login-locked = Too many failed attempts for this login; try again in { $wait }.
busy = The server is busy; try again in a moment.

## Changing one's password.
password-change = Change my password
password-current = Current password
password-new = New password
password-repeat = New password again
password-length = { $count ->
    [one] At least { $count } character.
   *[other] At least { $count } characters.
}
password-too-short = { $count ->
    [one] A password has at least { $count } character.
   *[other] A password has at least { $count } characters.
}
password-differ = The two new passwords differ; type it again.
password-wrong = This is not your current password.
password-locked = Too many wrong current passwords; try again in { $wait }.
password-changed = Your password is changed.
password-sessions-ended = { $count ->
    [one] You were logged out everywhere else ({ $count } other session).
   *[other] You were logged out everywhere else ({ $count } other sessions).
}
password-logs-out = Changing it logs you out on every other phone or computer.

## The team leader's page: /team and /team/DATE.
team-of = Team of { $leader }
team-pages = Team pages
team-none-published = No plan has been published yet.
team-chooser = Team leaders see their own team's published plan here. Open a team:
team-not-linked = Your login is not linked to a team leader yet; ask the manager.
team-none-for-date = No plan for your team has been published for { $date }.
team-none-yet = No plan has been published for your team yet. Check again later.
# Shown on the page's saved copy when the phone has no signal; { $time } is when it was saved.
team-saved-copy = saved at { $time } — may be out of date
team-yesterday-link = Yesterday: what your team picked
team-split-failed = The runner split could not be simulated: { $why }
team-preparing = Preparing your team's field plan
team-working-transport = Working out your team's tray transport

## The day at a glance, in large type at the top of the team leader's page.
glance-heading = The day at a glance
glance-fields = { $count ->
    [one] Field
   *[other] Fields
}
glance-start = Start
glance-finish = expected finish
glance-everyone-picks = everyone picks, nobody runs.
glance-no-runners = No runners: each picker carries their own trays.
glance-runs-trays = Runs the trays:
glance-not-ready = The field plan (finish time and who runs) is not ready yet.

## How the trays leave the field.
transport-label = Tray transport:
transport-by-manager = (chosen by the manager).
transport-by-comparison = (recommended by the transport comparison).
transport-stale-note = It was worked out before the team changed.
transport-not-compared = (the runner split; the transport has not been compared).
transport-pending = the runner split's
transport-when-ready = , when the field plan is ready.
transport-self = self-transport
carrying-robots = { $count ->
    [one] { $count } robot carries the trays
   *[other] { $count } robots carry the trays
}
carrying-self = Each picker carries their own trays

## The field plan: who picks which rows when, and who runs the trays.
plan-field-plan = Field plan
plan-fields = Fields:
plan-status = { $status ->
    [draft] draft
    [superseded] superseded
   *[published] published
}
plan-expected-finish = Expected finish:
plan-all-picking = (picking from { $start }; field { $field }; every member picks: { $carrying }).
plan-all-pick-note = The rows below are the runner split's plan for its { $pickers } pickers, without its runners' part (the field simulator plans a day only with runners, so it has no plan in which everyone picks). Take it as the order of the rows: its times assume runners; with everyone picking, expect the finish above instead (the transport comparison's estimate).
plan-unplanned-note = Those marked “no rows planned” pick too: give them the next free rows.
plan-with-split = (picking from { $start }; field { $field }; { $runners ->
    [one] { $runners } runner
   *[other] { $runners } runners
}, { $pickers ->
    [one] { $pickers } picker
   *[other] { $pickers } pickers
}).
plan-stale = The team has changed since this split was simulated; it is out of date.
plan-pickers-heading = Pickers: where to start, then each move
plan-pickers-hint = Times are clock times, picking from { $start }; rows are counted from 1; “rows 3–4” is the aisle between them.
# { $more } is 0 for a single row.
plan-rows = { $more ->
    [0] row { $rows }
   *[other] rows { $rows }
}
plan-start-in = Start in { $rows }
plan-done = Done
plan-unplanned = No rows planned: start on the next free rows
plan-runners-heading = Runners: pickups in order
plan-as-filled = takes trays as pickers fill them
plan-pickup = { $picker } tray { $tray } · row { $row }
plan-who = Who is in the team
plan-role = { $role ->
    [runner] runner
   *[picker] picker
}

## The printed sheet of a team (one A4 page).
print-hint = Times are clock times, picking from { $start }; rows are counted from 1. Each picker moves to the next rows at the time given.
print-picker = Picker
print-rows-from = Rows in order, from (h:mm)
print-nobody-runs = Nobody runs: { $carrying }. The rows are the runner split's for its pickers (the field simulator plans only with runners); the finish is the transport comparison's.
print-runner = Runner
print-trays = Trays
print-pickups = Pickups
print-pickers = Pickers
print-rows-served = Rows served
print-sequence-hint = A runner's pickups in order: time, picker (×trays when several in a row), r = row.
print-where-else = Each runner's pickups in order, tray by tray, are on the team leader's phone page (Harvest planner, “My team”, { $date }); this sheet gives each runner's share.

## The team's day after: /team/yesterday.
yesterday = Yesterday
yesterday-heading = Yesterday: team of { $leader }
yesterday-manager = The day after of every team is on the manager's “Yesterday” page.
yesterday-picked = { $date }: { $picked } kg picked.
yesterday-picked-of = { $date }: { $picked } kg picked of { $planned } kg planned.
yesterday-last-tray = Last tray at { $time }.
yesterday-nobody = Nobody scanned a tray for your team that day.
yesterday-per-person = Per person
yesterday-caption = Per person (* hours estimated from the scans)
yesterday-name = Name
yesterday-hours = Hours
yesterday-no-trays = No trays have been scanned yet.
yesterday-back = Your team's plan

## The progress of a job a page follows (the field plan being prepared).
job-not-started = not started
job-waiting = waiting for its turn
job-starting = starting
# { $unit } is what the job's steps are: runs of the field simulator, mostly.
job-steps = { $done } of { $total } { $unit ->
    [steps] steps
    [team-day] team-day runs
   *[runs] runs
}
job-left = { $steps }, { $left } left
job-finished = finished
job-failed = failed: { $why }
jobs-finished = { $ended } of { $count } finished
jobs-now = now { $running }
jobs-waiting = { $count } waiting
left-seconds = about { $count } s
left-minutes = about { $count } min
left-hours = about { $hours } h { $minutes } min
job-refresh = Refresh
job-announce-finished = finished; the result is on the page.
job-announce-stopped = stopped; the page says why.

## The error page (its reason and message are English for now).
error-back = Back to the start page
error-log-in-again = Log in as someone else
