## The manager's season review (review.html, and its result, _review_result.html): every
## method replayed on the season's days and compared. English only for now.

## The page and its form (review.html).
review-title = Season review
# Followed by the command's name, harvest evaluate, in code type.
review-intro = Every method replayed on every day with yield estimates and scored by the same worker model as the farm's own teams (“actual”), like
review-from = First date
review-to = Last date
review-run = Run the review
# $message: why, as the server words it.
review-failed = The replay could not run: { $message }.
review-retry = “Run the review” tries again.
review-not-run = Not run for this range since the data last changed; below is the last review computed. “Run the review” replays the range.
review-never = The season has not been reviewed yet: choose the range (empty for the whole season) and run the review.

## A finished review (_review_result.html), a section a mode (Historic, Live).
# $mode: the mode's name; $from and $to: the first and last dates; $count: how many days.
review-mode-heading = { $mode }: { $from } – { $to }, { $count ->
    [one] { $count } day
   *[other] { $count } days
}
# After the mode's explanation: the method-days (a method on a day) that could not be planned.
review-skipped = { $count ->
    [one] { $count } method-day could not be planned and is left out.
   *[other] { $count } method-days could not be planned and are left out.
}
# A screen reader's label of a chart: $metric is the metric's title, $mode the mode's name.
review-box-plots = Box plots of { $metric } per method, { $mode }
# $metric: the metric's title.
review-no-days = { $metric }: no days to show.
review-quality = How good the plans are
# A screen reader's label of the table; $mode: the mode's name.
review-quality-region = How good the plans are, { $mode }
review-quality-hint = Each day's plans against the best possible: a bound that no allocation of the day's workers can beat. A plan at 0.40 % is at most 0.40 % slower than the best plan; "proven optimal" means none is faster.
review-method = Method
review-median = Median above the best possible
review-worst = Worst day
review-proven = Days proven optimal
review-opt-days = OPT day by day
