## The manager's overview page: /. English only for now (the manager's pages may stay English).

## The season at a glance.
overview-title = Overview
overview-heading = The season at a glance
overview-facts = Facts
overview-last-import = Last import
# After the last import's file name, kind and time: how many of its rows were taken in.
overview-accepted = { $count } accepted
overview-already-stored = { $count } already stored
overview-rejected = { $count } rejected
# Followed by a link, overview-import-files.
overview-nothing-imported = nothing imported yet —
overview-import-files = import the farm's files
overview-workers = Workers
overview-fields = Fields
overview-days-of-data = Days of data
# { $date } is the day's date, 2026-06-06.
overview-today-plan = Today's plan ({ $date })
overview-tomorrow-plan = Tomorrow's plan ({ $date })
# A link to the planning page of a day that has no plan yet.
overview-plan-it = plan it
overview-under-way = Under way
# A link to the day's live page; { $date } is its date.
overview-under-way-day = { $date }, the day as it goes
overview-yesterday = Yesterday
# A link to the last day with data against its plan; { $date } is its date.
overview-yesterday-day = { $date }, against its plan
overview-no-picking = no picking yet
overview-topup = Top-up so far
# { $amount } is in pounds and pence, 12.34; followed by a link to the Pay page in brackets.
overview-topup-season = £{ $amount } this season
overview-topup-pay = pay
overview-topup-stale = £{ $amount } this season before the latest change, which is being worked in: reload in a moment
overview-topup-working = being worked out: reload in a moment
overview-latest-plan = Latest planned date
overview-no-plans = no plans yet
# { $backend } is the database's name: SQLite or PostgreSQL.
overview-database = Database: { $backend }
overview-season-review = Season review

## What needs a person.
# { $count } is how many warnings follow.
overview-needs-person = Needs a person ({ $count })
overview-nothing-waiting = Nothing waiting.
# Before a field's id, in bold, and a colon.
overview-field = Field
overview-fruit-unknown = its fruit is unknown, so its check-ins are left out of the worker model and its estimates cannot be planned.
overview-no-field-map = no field map describes it yet.
overview-import-field-map = Import a field map
# After an import's file name and a colon.
overview-rejects-waiting = { $count ->
    [one] { $count } rejected row waiting
   *[other] { $count } rejected rows waiting
}
# Before a worker's id (a link); overview-worker-no-data follows it.
overview-worker = Worker
# { $week } is the date of the Monday of the week, 2026-06-01.
overview-worker-no-data = is on the list of the week of { $week } but has no data at any fruit
# Followed by a link, overview-see-workers.
overview-more-workers = { $count ->
    [one] … and { $count } more worker on that list with no data:
   *[other] … and { $count } more workers on that list with no data:
}
overview-see-workers = see the workers

## The chart.
overview-daily-heading = Fruit picked per day
overview-daily-chart = Kilograms picked per day
