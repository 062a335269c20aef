## The manager's page of robots for the season (fleet.html, and its result,
## _fleet_result.html): how many crop-transport robots to hire. English only for now.

## The page and its form (fleet.html).
robots-title = Robots for the season
# Cut around a link to the transport costs on Settings and the command's name in code type:
# "… and priced at the pay rules and the transport costs in force that day, like harvest robots --season."
robots-intro = How many crop-transport robots to hire: every day with a plan or check-ins is simulated with each fleet size shared between the day's teams (in proportion to each team's trays per hour), and priced at the pay rules and the
robots-transport-costs = transport costs
robots-intro-end = in force that day, like
robots-from = First date
robots-to = Last date
robots-fleets = Fleet sizes
robots-size = Size the fleet
# $message: why, as the server words it.
robots-failed = The sizing could not run: { $message }.
robots-retry = “Size the fleet” tries again.
robots-not-run = Not sized for this range and these fleets since the data or the costs last changed; below is the last sizing computed.
robots-never = No fleet has been sized yet: choose the range (empty for the whole season) and the fleet sizes, and size the fleet.

## A sizing (_fleet_result.html).
# The heading: the range's first and last dates.
robots-range = { $from } to { $to }
# Before the recommended fleet (count-robots, in bold) and the reason for it.
robots-recommended = Recommended:
# $days: the days (dates, separated by commas) the recommended fleet would not finish in time.
robots-late = Not picked by the picked-by time with it: { $days }.
# $days: days sized; $actual: of them, days with the farm's actual teams; $teamdays: team-days;
# $kg: the kilograms; $simulations: how many simulations ran.
robots-basis = { $days } days ({ $actual } with the farm's actual teams at the worker model's speeds, the others as planned), { $teamdays } team-days, each team on its largest mapped field ({ $kg } kg); { $simulations } simulations. A team uses its robots only when they make it faster than carrying its own trays; the fleet is paid for every day.
# $days: days left out with no team; $teamdays: team-days left out.
robots-left-out = Left out: { $days } days with neither a plan nor check-ins, { $teamdays } team-days without a member or a mapped field.
# $teamdays: how many team-days had a team larger than its field holds.
robots-cut = On { $teamdays } team-days the team was larger than its field holds (two a furrow): a crew spread along its speeds was simulated.
robots-robots = Robots
robots-team-hours = Team hours
robots-robot-hours = Robot hours
robots-pickers = Pickers
robots-robots-cost = Robots' cost
robots-per-kg = Per kg
robots-late-days = Late days
robots-mean-finish = Mean finish
robots-chart = Cost per kg and late days against the fleet size
