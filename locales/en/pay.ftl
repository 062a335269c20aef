## The manager's pay page (pay.html): the payroll of a range of days, per worker and pay
## period, and whether the piece rate is fair. English only for now.

## The form.
pay-title = Pay
pay-from = First day
pay-to = Last day
pay-period = Pay period
pay-week-starts = A week starts on
pay-assess = Top up to the minimum over
pay-show = Show

## The payroll.
# $from and $to: the range's first and last days.
pay-none = Nobody clocked in or scanned a tray from { $from } to { $to }.
# $workers is count-workers ("12 workers"); $hours the hours worked (123.50); $piece, $topup and
# $total are amounts of money (123.45); $assessment is what the top-up is assessed over
# (period, day, spell); $rules the other assessments' top-ups ("per spell £x, per day £y").
pay-summary = { $workers }, { $hours } hours: piece pay £{ $piece }, top-up £{ $topup } (assessed per { $assessment }; { $rules }), paid £{ $total }.
# Followed by the links CSV and XLSX.
pay-download = Download the payroll:
pay-region = Pay per worker
pay-caption = Per worker and pay period (* hours estimated from the scans: no timesheet; † corrected by a manager)
pay-worker = Worker
pay-period-from = Period from
pay-hours = Hours
pay-kg = kg
pay-piece = Piece £
pay-minimum = Minimum £
pay-topup = Top-up £
pay-total-column = Total £
# The table's last row: the totals.
pay-total = Total

## Is the piece rate fair.
pay-fair-region = Is the piece rate fair
pay-fair-caption = Is the piece rate fair? The average worker's piece pay per hour spent on each fruit, against the fair multiple of the minimum (Settings)
pay-fruit = Fruit
pay-workers = Workers
pay-earned = Earned an hour
pay-fair-column = Fair
# Whether a fruit's piece rate is fair, in the table's last column.
pay-fair = fair
pay-below-fair = below fair
# Cut around a link to the Settings page: "… minimum wage on Settings, each in force …".
pay-legal = Pay is worked out to the rules given — the farm's dated piece rates and minimum wage on
pay-settings = Settings
pay-legal-end = , each in force from its date — and is not legal advice.
