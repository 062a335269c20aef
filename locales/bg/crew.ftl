## Harvest planner: български.

language-name = Български
decimal-separator = ,

date = { $weekday }, { $day } { $month } { $year } г.
weekday-1 = понеделник
weekday-2 = вторник
weekday-3 = сряда
weekday-4 = четвъртък
weekday-5 = петък
weekday-6 = събота
weekday-7 = неделя
month-1 = януари
month-2 = февруари
month-3 = март
month-4 = април
month-5 = май
month-6 = юни
month-7 = юли
month-8 = август
month-9 = септември
month-10 = октомври
month-11 = ноември
month-12 = декември

count-workers = { $count ->
    [one] { $count } работник
   *[other] { $count } работници
}
count-runners = { $count ->
    [one] { $count } носач
   *[other] { $count } носачи
}
count-robots = { $count ->
    [one] { $count } робот
   *[other] { $count } робота
}
duration-seconds = { $count ->
    [one] { $count } секунда
   *[other] { $count } секунди
}
duration-minutes = { $count ->
    [one] { $count } минута
   *[other] { $count } минути
}
unit-kg = кг

nav-main = Главно меню
nav-overview = Преглед
nav-imports = Внасяне на данни
nav-plan = План
nav-workers = Работници
nav-review = Равносметка на сезона
nav-robots = Роботи
nav-pay = Заплащане
nav-settings = Настройки
nav-people = Потребители
nav-my-team = Моят екип
log-out = Изход

language = Език
language-change = Смени

log-in = Вход
login-name = Потребител
login-password = Парола
login-none = Нямате потребител? Мениджърът го добавя на страницата „Потребители“ (или с harvest user add).
login-enter-login = Въведете потребителско име.
login-invalid = Потребителското име съдържа само букви, цифри и . _ @ - (най-много 64).
login-enter-password = Въведете парола.
login-wrong = Грешно потребителско име или парола.
login-too-many-here = Твърде много влизания от този адрес; опитайте отново след { $wait }.
login-locked = Твърде много неуспешни опити за този потребител; опитайте отново след { $wait }.
busy = Сървърът е зает; опитайте отново след малко.

password-change = Смяна на паролата
password-current = Текуща парола
password-new = Нова парола
password-repeat = Новата парола отново
password-length = { $count ->
    [one] Поне { $count } знак.
   *[other] Поне { $count } знака.
}
password-too-short = { $count ->
    [one] Паролата има поне { $count } знак.
   *[other] Паролата има поне { $count } знака.
}
password-differ = Двете нови пароли се различават; въведете я отново.
password-wrong = Това не е текущата ви парола.
password-locked = Твърде много грешни текущи пароли; опитайте отново след { $wait }.
password-changed = Паролата е сменена.
password-sessions-ended = { $count ->
    [one] Излязохте навсякъде другаде ({ $count } друга сесия).
   *[other] Излязохте навсякъде другаде ({ $count } други сесии).
}
password-logs-out = Смяната ѝ ви изважда от всеки друг телефон или компютър.

team-of = Екип: { $leader }
team-pages = Страници на екипите
team-none-published = Още няма публикуван план.
team-chooser = Тук бригадирите виждат публикувания план на своя екип. Отворете екип:
team-not-linked = Вашият потребител още не е свързан с бригадир; попитайте мениджъра.
team-none-for-date = Няма публикуван план за вашия екип за { $date }.
team-none-yet = Още няма публикуван план за вашия екип. Проверете по-късно.
team-saved-copy = запазено в { $time } — може да е остаряло
team-yesterday-link = Вчера: какво набра вашият екип
team-split-failed = Разпределението на носачите не можа да се изчисли: { $why }
team-preparing = Подготвя се планът на полето за вашия екип
team-working-transport = Изчислява се извозването на щайгите за вашия екип

glance-heading = Денят накратко
glance-fields = { $count ->
    [one] Поле
   *[other] Полета
}
glance-start = Начало
glance-finish = очакван край
glance-everyone-picks = всички берат, никой не носи.
glance-no-runners = Без носачи: всеки берач сам носи щайгите си.
glance-runs-trays = Щайгите носят:
glance-not-ready = Планът на полето (час на края и кой носи) още не е готов.

transport-label = Извозване на щайгите:
transport-by-manager = (избрано от мениджъра).
transport-by-comparison = (препоръчано от сравнението на извозването).
transport-stale-note = Изчислено е, преди екипът да се промени.
transport-not-compared = (по разпределението на носачите; извозването не е сравнявано).
transport-pending = по разпределението на носачите
transport-when-ready = , когато планът на полето е готов.
transport-self = всеки сам
carrying-robots = { $count ->
    [one] { $count } робот извозва щайгите
   *[other] { $count } робота извозват щайгите
}
carrying-self = Всеки берач сам носи щайгите си

plan-field-plan = План на полето
plan-fields = Полета:
plan-status = { $status ->
    [draft] чернова
    [superseded] заменен
   *[published] публикуван
}
plan-expected-finish = Очакван край:
plan-all-picking = (начало в { $start }; поле { $field }; берат всички: { $carrying }).
plan-all-pick-note = Редовете по-долу са планът на разпределението за неговите берачи ({ $pickers }), без частта на носачите (моделът на полето планира ден само с носачи, затова няма план, в който берат всички). Ползвайте го като ред на редовете: часовете му предполагат носачи; когато берат всички, очаквайте края, посочен по-горе (оценката от сравнението на извозването).
plan-unplanned-note = Отбелязаните с „няма планирани редове“ също берат: дайте им следващите свободни редове.
plan-with-split = (начало в { $start }; поле { $field }; { $runners ->
    [one] { $runners } носач
   *[other] { $runners } носачи
}, { $pickers ->
    [one] { $pickers } берач
   *[other] { $pickers } берачи
}).
plan-stale = Екипът се промени след изчисляването; този план е остарял.
plan-pickers-heading = Берачи: откъде да започнат, после всяко преместване
plan-pickers-hint = Часовете са по часовник, брането започва в { $start }; редовете се броят от 1; „редове 3–4“ е пътеката между тях.
plan-rows = { $more ->
    [0] ред { $rows }
   *[other] редове { $rows }
}
plan-start-in = Започнете: { $rows }
plan-done = Край
plan-unplanned = Няма планирани редове: започнете от следващите свободни редове
plan-runners-heading = Носачи: вземане на щайгите по ред
plan-as-filled = взема щайгите, щом берачите ги напълнят
plan-pickup = { $picker }, щайга { $tray } · ред { $row }
plan-who = Кой е в екипа
plan-role = { $role ->
    [runner] носач
   *[picker] берач
}

print-hint = Часовете са по часовник, брането започва в { $start }; редовете се броят от 1. Всеки берач минава на следващите редове в посочения час.
print-picker = Берач
print-rows-from = Редове по ред, от (ч:мм)
print-nobody-runs = Никой не носи: { $carrying }. Редовете са от разпределението за неговите берачи (моделът на полето планира само с носачи); краят е от сравнението на извозването.
print-runner = Носач
print-trays = Щайги
print-pickups = Вземания
print-pickers = Берачи
print-rows-served = Обслужвани редове
print-sequence-hint = Вземанията на носача по ред: час, берач (×щайги, когато са няколко подред), r = ред.
print-where-else = Вземанията на всеки носач по ред, щайга по щайга, са на страницата на бригадира в телефона (Harvest planner, „Моят екип“, { $date }); този лист дава дела на всеки носач.

yesterday = Вчера
yesterday-heading = Вчера: екип на { $leader }
yesterday-manager = Денят след за всеки екип е на страницата на мениджъра „Вчера“.
yesterday-picked = { $date }: набрани { $picked } кг.
yesterday-picked-of = { $date }: набрани { $picked } кг от { $planned } кг по план.
yesterday-last-tray = Последна щайга в { $time }.
yesterday-nobody = Никой не е сканирал щайга за вашия екип в този ден.
yesterday-per-person = По хора
yesterday-caption = По хора (* часовете са оценени по сканиранията)
yesterday-name = Име
yesterday-hours = Часове
yesterday-no-trays = Още не е сканирана нито една щайга.
yesterday-back = Планът на вашия екип

job-not-started = не е започнато
job-waiting = чака реда си
job-starting = започва
job-steps = { $done } от { $total } { $unit ->
    [steps] стъпки
    [team-day] прогона на екипни дни
   *[runs] прогона
}
job-left = { $steps }, остават { $left }
job-finished = готово
job-failed = неуспешно: { $why }
jobs-finished = готови { $ended } от { $count }
jobs-now = сега { $running }
jobs-waiting = чакат: { $count }
left-seconds = около { $count } с
left-minutes = около { $count } мин
left-hours = около { $hours } ч { $minutes } мин
job-refresh = Опресни
job-announce-finished = готово; резултатът е на страницата.
job-announce-stopped = спряно; страницата казва защо.

## The error page (its reason and message are English for now).
error-back = Към началната страница
error-log-in-again = Вход като друг човек
