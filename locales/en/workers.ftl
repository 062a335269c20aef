## The manager's worker pages: /workers (the table of every worker) and /workers/ID (one
## worker's levels, speed chart and pay). English only for now.

## The table of workers: /workers.
workers-title = Workers
workers-name-or-id = Name or ID
workers-fruit = Fruit
workers-min-level = Minimum level
# The filters' choice that filters nothing.
workers-any = any
workers-filter = Filter
# { $shown } of the { $count } workers are in the table below.
workers-shown = { $count ->
    [one] { $shown } of { $count } worker.
   *[other] { $shown } of { $count } workers.
}
workers-table-hint = Speeds are the model's (g/s); “—” means no data yet. Select a column heading to sort.
workers-table = Workers
# Explains the * after a level.
workers-set-note = * set by a manager.

## One worker: /workers/ID.
# { $id } is the worker's id, as the farm's lists give it.
workers-worker = Worker { $id }
workers-all = ← All workers
workers-not-active = Not active.
workers-levels-caption = Speed and level per fruit
workers-col-fruit = Fruit
workers-col-level = Level
workers-col-model = Model g/s
workers-col-measured = Measured g/s
# After a level the manager set by hand.
workers-set-by-manager = (set by manager)
workers-chart = Picking speed per day, one series per fruit, the model's speed dashed
workers-no-chart = No picking day with two or more trays yet: no speed to chart.

## Their pay this season.
workers-pay-heading = Pay this season
workers-no-pay = No hours or trays this season yet.
workers-pay-table = Pay per period
# { $assessment } is what the minimum wage is assessed over: spell, day or period.
workers-pay-caption = Per pay period, the top-up assessed per { $assessment } (* hours estimated from the scans, † corrected)
workers-col-period = Period from
workers-col-hours = Hours
workers-col-kg = kg
workers-col-piece = Piece £
workers-col-topup = Top-up £
workers-col-total = Total £
workers-col-per-hour = £ an hour
# The row of the season's totals.
workers-season = Season

## Setting a level by hand.
workers-levels-heading = Set a level by hand
workers-levels-hint = A level you set wins over the data and survives every rebuild of the model; “model decides” removes it.
# { $fruit } is the fruit's name, capitalised: Strawberry.
workers-fruit-level = { $fruit } level
# The choice that removes a level set by hand.
workers-model-decides = model decides
# { $fruit } is the fruit's name: strawberry.
workers-save = Save { $fruit }
