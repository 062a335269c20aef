## The manager's page of the day as it goes (today.html): the teams so far, the re-plan of
## the rest of the day, the fields and the workers. English only for now.

## The top of the page.
# The page's title; $date is the day (2026-06-06).
today-title = Today, { $date }
# The heading; $date is the day, $time the h:mm the page shows the day as at.
today-heading = Today: { $date } at { $time }
# A link's text: a plan by its number.
today-plan-number = plan #{ $id }
# Instead of a plan, when the day has none.
today-no-plan = no plan: the field map's teams
# $time: the h:mm of the day's first scan.
today-started = picking started { $time }
today-day-after = the day after
# Before a link to the new plan (today-plan-number), followed by today-accepted-rest.
today-accepted = Accepted:
today-accepted-rest = is the day's published plan now (the earlier version is kept, superseded). The moved workers' team leaders see their new teams when their pages next have signal; the audit trail records it.
today-at = The day as at (hours:minutes)
today-show = Show
today-at-hint = The day so far is every tray scanned by then. Push the packhouse's scans more often (the import API, or a partial day's file: rows already stored are recognised) and the page follows.
# $date: the day.
today-none = { $date } has no plan and no yield estimates: nothing to follow.

## The teams.
today-teams = Teams
today-teams-region = Teams today
today-team = Team
today-scanned = Scanned
today-not-yet = Not yet
today-rate-last-hour = kg/h, last hour
today-rate-since-start = kg/h, since start
today-kg-left = kg left
today-planned-finish = Planned finish
today-projected-finish = Projected finish
# $people: the workers, by name and id, separated by commas.
today-sent-here = Sent here by the re-plan, not scanned here yet: { $people }.
# $people: the workers, by name and id, separated by commas.
today-not-scanned = Not scanned yet (absent, late or running trays): { $people }.
today-projected-hint = The projected finish is what each team has left at its last hour's rate (its rate since the start when the last hour had no tray).
today-chart = Picked against the plan
today-chart-label = Kilograms picked per field against the time of day, beside the plan's line

## The re-plan.
today-replan = Re-plan the rest of the day
# $minutes is duration-minutes ("5 minutes"); followed by a link to the Settings page in brackets.
today-replan-hint = The fewest moves between teams that bring the day's end forward most: what each field has left, the workers scanning now, their speeds updated with today's trays, each move losing { $minutes }
today-settings = Settings
today-max-moves = At most (moves)
today-replan-run = Re-plan
today-moves-region = Proposed moves
today-moves = The moves
today-worker = Worker
today-from = From
today-to = To
today-finishes-region = Finishes without and with the moves
today-finishes = Each team's finish
today-finish-as-is = Finish as it is
today-finish-with-moves = With the moves
today-accept = Accept the moves: publish the plan's new version

## The fields.
today-fields = Fields
today-fields-region = Fields today
today-field = Field
today-estimate-kg = Estimate kg
today-picked-kg = Picked kg
today-left-kg = Left kg
today-trays = Trays
# Beside a field's estimate that has grown: $kg is the estimate the plan had.
today-grew-from = grew from { $kg }
today-grew-hint = A field picked past its estimate grows it: by its last hour's kilograms while it is still being picked, to what was picked once it is not.

## The workers.
today-workers = Workers
today-workers-region = Workers today
today-team-now = Team now
today-kg = kg
today-speed-today = g/s today
today-speed-modelled = g/s modelled
