## The manager's planning pages: choosing a date (plan_pick.html), the day's form
## (plan_form.html) and a stored plan (plan_show.html). English only for now.

## Choosing a date to plan (plan_pick.html).
planning-pick-title = Plan
planning-pick-heading = Plan a day
planning-pick-date = Picking date
planning-pick-date-hint = Suggested: the first day after the last check-ins that has yield estimates.
planning-pick-open = Open the day's plan
planning-pick-recent = Recent plans
planning-pick-none = No plan has been generated yet.
planning-pick-plan = Plan
planning-pick-date-column = Date
planning-pick-method = Method
planning-pick-status = Status
planning-pick-execution-time = Execution time
# After a plan's method, when a manager moved workers by hand.
planning-pick-edited = (edited)

## The day's form (plan_form.html).
# The page's title and heading; $date is the picking date (2026-06-06).
planning-form-title = Plan { $date }
# Before a link to the date's draft plan (planning-plan-number).
planning-form-draft = This date has a draft:
# A link's text: a plan by its number.
planning-plan-number = plan #{ $id }
planning-form-draft-replaced = Generating again replaces it.
# The sentence is cut around the file name (yields_DATE.csv) and the link to the Imports page:
# "There are no yield estimates for DATE: import FILE on the Imports page, then come back."
planning-form-no-yields = There are no yield estimates for { $date }: import
planning-form-no-yields-on = on the
planning-form-imports-page = Imports page
planning-form-no-yields-then = , then come back.
planning-form-fields = Fields to pick
planning-form-field = Field
planning-form-fruit = Fruit
planning-form-yield = Estimated yield (kg)
planning-form-leader = Team leader
# A screen reader's label of a field's yield box; $field is the field's id.
planning-form-yield-of = Estimated yield of { $field } in kg
# A screen reader's label of a field's team leader box; $field is the field's id.
planning-form-leader-of = Team leader of { $field }
planning-form-fields-hint = Fields with the same team leader form one team, picked one after another.
# $listed: how many workers are on the week's list.
planning-form-absent = Absent workers ({ $listed } on the week's list)
# $listed: how many workers are on the week's list; $count: how many are ticked absent.
planning-form-absent-some = Absent workers ({ $listed } on the week's list, { $count } absent)
planning-form-absent-hint = Tick who will not come. Grouped by the team each was in on the last plan, by name.
planning-form-find = Find a worker
planning-form-find-placeholder = Part of a name or ID
planning-form-find-none = No worker on the list matches.
planning-form-method = Method
planning-form-generate = Generate the plan
planning-form-generate-hint = Every method is scored on the same input; the chosen one is stored as the draft.
planning-form-another-date = Another date

## A stored plan (plan_show.html).
# The page's title and heading; $id is the plan's number, $date its picking date.
planning-show-title = Plan #{ $id } for { $date }
# After the plan's method, when a manager moved workers by hand.
planning-show-adjusted = adjusted by hand
# $workers is count-workers ("12 workers"), $teams is planning-count-teams ("3 teams").
planning-show-size = { $workers } in { $teams }
planning-count-teams = { $count ->
    [one] { $count } team
   *[other] { $count } teams
}
# $time: when the plan was generated (2026-06-05 18:02).
planning-show-generated = generated { $time }
# $time: when the plan was published.
planning-show-published = published { $time }
planning-show-publish = Publish this plan
planning-show-publish-hint = Team leaders see the published plan; the date's earlier published plan is superseded.
# Followed by a link, planning-show-plan-again.
planning-show-superseded = This plan was superseded by a later published plan of { $date }; it is read-only.
planning-show-plan-again = Plan the date again
# Cut around a link: "… To change the day, generate a new draft and publish it."
planning-show-read-only = This plan is published and read-only. To change the day,
planning-show-new-draft = generate a new draft
planning-show-and-publish = and publish it.
planning-show-metrics = The day's metrics
# $change: the last move by hand, as the server words it ("W004 from Ana to Ben").
planning-show-last-move = Last move: { $change }. The change column compares with the plan before it.
planning-show-metric = Metric
planning-show-this-plan = This plan
planning-show-change = Change
# A column of the metrics table: $method is a method's name (RR1, OPT).
planning-show-as-generated = { $method } as generated
# Before the list of absent workers.
planning-show-absent = Absent:
planning-show-teams = Teams
planning-show-simulate = Simulate every team's runner split
planning-show-print = Print every team
planning-show-day-after = How the day went
# ept: the team's estimated picking time; $ept is a duration (3:25).
planning-show-ept = ept { $ept }
# How many of a team's workers have not picked the team's fruit before.
planning-show-new-to-fruit = { $count } new to the fruit
planning-show-runner-split = Runner split →
planning-show-run-again = Run it again
planning-show-worker = Worker
planning-show-level = Level
planning-show-speed = Speed g/s
planning-show-move-to = Move to
# A worker's role on the team.
planning-show-runner = runner
# A screen reader's label of a worker's "move to" list: $name (the worker's name) and $id.
planning-show-move-named = Move { $name } ({ $id }) to
# The same, for a worker whose name is not known: $id.
planning-show-move-id = Move { $id } to
planning-show-move = Move
planning-show-audit = Who did it
planning-show-all-plans = All plans
planning-show-plan-date-again = Plan { $date } again
