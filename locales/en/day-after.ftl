## The manager's page of a day after it (day_after.html): how the day went against its plan,
## per team, field and worker, with the day's pay and the manager's corrections of hours.
## English only for now.

## The top of the page.
# The page's title; $date is the day (2026-06-06).
day-after-title = The day after, { $date }
# The heading; $date is the day.
day-after-heading = The day after: { $date }
day-after-day-before = ← the day before
day-after-day-after = the day after →
day-after-payroll = the day's payroll
day-after-corrected = Saved: the correction replaces the worker's hours for this day in pay, and the audit trail records it.
# $date: the day.
day-after-none = Nobody clocked in or scanned a tray on { $date }.

## The day's facts.
# What the day is compared with: a plan, or the field map's teams.
day-after-against = Against
# A link's text: a plan by its number.
day-after-plan-number = plan #{ $id }
day-after-no-plan = no plan: the field map's teams
day-after-came = Came
# $workers is count-workers ("12 workers"); $hours the hours worked (7.50).
day-after-came-value = { $workers }, { $hours } hours
day-after-paid = Paid
# $total and $piece are amounts of money (123.45).
day-after-paid-value = £{ $total } (piece pay £{ $piece })
day-after-topup = Top-up
# After the day's top-up; $amount is an amount of money (12.34).
day-after-predicted = the plan predicted £{ $amount }

## The teams.
day-after-teams = Teams
day-after-finish-chart = Planned and actual finish per team
day-after-team = Team
day-after-planned-finish = Planned finish
day-after-last-scan = Last scan
day-after-planned-kg = Planned kg
day-after-picked-kg = Picked kg
day-after-cost-per-kg = Cost per kg
# How many of the team's planned workers came: "5 of 6".
day-after-came-of = { $came } of { $planned }
# $people: the workers' names, separated by commas.
day-after-absent = Planned, did not come: { $people }.
# $people: the workers' names, separated by commas.
day-after-joined = Picked here, planned elsewhere: { $people }.

## The fields.
day-after-fields = Fields
day-after-field = Field
day-after-trays = Trays
day-after-cost-hint = Cost per kg apportions each worker's pay to the fields they picked, by kilograms (a runner's to their team's fields): for comparing teams and fields, not a payment.

## The workers and the correction of their hours.
day-after-workers = Workers
day-after-topup-chart = Top-up per worker
day-after-correct-of = Correct the hours of
day-after-choose-worker = choose a worker
day-after-paid-time = Paid time (hours:minutes)
day-after-why = Why
day-after-correct = Correct
day-after-pay-region = Hours and pay per worker
day-after-hours-caption = Hours: * estimated from the scans (no timesheet), † corrected by a manager
day-after-worker = Worker
day-after-kg = kg
day-after-hours = Hours
day-after-kg-per-h = kg/h
day-after-piece = Piece £
day-after-topup-column = Top-up £
day-after-total = Total £
# Before the team a worker was planned in, when they picked for another.
day-after-planned = planned:
# $worker: the worker's name; $manager: who corrected the hours.
day-after-corrected-by = { $worker }'s hours corrected by { $manager }
# $worker: the worker's name; $manager: who corrected the hours; $reason: why, as they wrote it.
day-after-corrected-by-why = { $worker }'s hours corrected by { $manager }: “{ $reason }”
# A screen reader's label of the button that removes a correction; $worker: the worker's name.
day-after-remove-label = Remove the correction of { $worker }
day-after-remove = Remove
day-after-legal = Pay is worked out to the farm's rules on Settings and is not legal advice.
