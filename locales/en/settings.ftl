## The manager's Settings page: /settings (the working day, the pay rules, the transport costs,
## the picked-by times and the fairness of the piece rates). English only for now.

## The working day and the pay period.
settings-title = Settings
settings-saved = Saved. Plans generated or changed from now on, pay, and the Season review use these rules (stored plans keep the figures they were made with); the team pages use the start at once.
settings-day-legend = The working day and the pay period
settings-day-hint = The team pages and printed sheets give the field plan's times as clock times from the start. A re-plan of the rest of a day (Today) costs each move the minutes it loses walking between fields. Piece pay is held against the minimum wage over the window chosen here; the Pay page shows what the other two would pay beside it.
settings-period = A pay period is
settings-week-starts = A week starts on
settings-assess = Top up to the minimum over
settings-save = Save

## The tables of dated rules (minimum wage, piece rates, transport costs).
settings-col-from = From
settings-remove = Remove
# Beside the row in force; { $date } is the last day with picking, 2026-06-06.
settings-in-force-on = in force on { $date }
settings-in-force = in force
settings-add-or-replace = Add or replace

## The minimum wage.
settings-wage-heading = Minimum wage
settings-wage-hint = Each rate applies from its date until the next one's, so every day is paid at the rate in force then. Shipped with the UK National Living Wage (21 and over).
settings-wage-table = Minimum wage
settings-col-per-hour = £ per hour
# { $from } is the date the rate applies from, in the button's label for screen readers.
settings-remove-wage = Remove the wage from { $from }

## The piece rates.
settings-rates-heading = Piece rates
settings-rates-hint = Each fruit's rate applies from its date until its next one's: per kg, per tray scanned, or per punnet (a tray holds so many). Plans estimate a per-tray rate per kg at the fruit's mean stored tray.
settings-rates-table = Piece rates
settings-col-fruit = Fruit
settings-col-rate = Rate
settings-remove-rate = Remove the { $fruit } rate from { $from }
settings-fruit = Fruit
# How a piece rate is paid: per kg, per tray or per punnet.
settings-paid = Paid
settings-check = Check
# What a rate checked would have paid. { $rate } is as the table writes it (£0.70 per kg);
# { $would_pay } and { $paid } are pounds and pence, 12.34.
settings-check-result = { $fruit } at { $rate } from { $from }: over the season so far ({ $kg } kg in { $trays ->
    [one] { $trays } tray
   *[other] { $trays } trays
}) it would have paid £{ $would_pay } in piece pay, against £{ $paid } at the rates in force.
# { $speed } is in grams a second; { $earns } and { $target } are pounds and pence. Followed
# by settings-fair or settings-below-fair and a full stop.
settings-check-fairness = The average worker ({ $speed } g/s, the mean of { $workers } measured speeds) would earn £{ $earns } an hour by it, against £{ $target } fair:
settings-fair = fair
settings-below-fair = below fair
settings-check-nothing-saved = Nothing was saved: "Add or replace" stores it.

## The transport costs.
settings-costs-heading = Transport costs
settings-costs-hint = What carrying the trays costs, to compare a team's self-transport, runners and robots by cost per kg (the team pages recommend the cheapest that finishes by the picked-by time). Each row applies from its date until the next one's. The pickers' pay comes from the pay rules above. Without a row in force the comparison shows the fastest.
settings-costs-table = Transport costs
settings-col-runner = Runner an hour
settings-col-robot-hour = Robot an hour
settings-col-robot-day = Robot a day
settings-col-picked-by = Picked by
settings-remove-costs = Remove the transport costs from { $from }
settings-no-costs = No transport costs yet.

## The picked-by time per field.
settings-picked-by-heading = Picked by, per field
settings-picked-by-hint = A field that must be picked earlier or later than the farm's time (its packhouse cut-off, or the heat of the day on it). Empty: the farm's picked-by time.
settings-no-fields = No fields yet: import a field map.
settings-picked-by-table = Picked-by time per field
settings-col-field = Field
# { $field } is the field's id, in labels for screen readers.
settings-picked-by-on = Picked by on { $field }
settings-save-picked-by = Save the picked-by time of { $field }

## Is each piece rate fair?
settings-fairness-heading = Is each piece rate fair?
# { $date } is the day whose minimum wage is used, 2026-06-06.
settings-fairness-hint = Rules tie a piece rate to what an average worker earns by it: the UK's rated output work asks for 120 % of the minimum an hour, Australia's Horticulture Award 115 %. The speeds are the worker model's measured ones; the minimum is the one in force on { $date }.
settings-no-speeds = No worker has a measured speed yet: import check-ins.
settings-fairness-table = Is the piece rate fair
settings-col-speed = Average speed
settings-col-earns = Earns an hour
settings-col-fair = Fair
# { $speed } is in grams a second.
settings-speed = { $speed } g/s
