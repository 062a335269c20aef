## Harvest planner: русский.

language-name = Русский
decimal-separator = ,

date = { $weekday }, { $day } { $month } { $year } г.
weekday-1 = понедельник
weekday-2 = вторник
weekday-3 = среда
weekday-4 = четверг
weekday-5 = пятница
weekday-6 = суббота
weekday-7 = воскресенье
month-1 = января
month-2 = февраля
month-3 = марта
month-4 = апреля
month-5 = мая
month-6 = июня
month-7 = июля
month-8 = августа
month-9 = сентября
month-10 = октября
month-11 = ноября
month-12 = декабря

count-workers = { $count ->
    [one] { $count } работник
    [few] { $count } работника
   *[many] { $count } работников
}
count-runners = { $count ->
    [one] { $count } подносчик
    [few] { $count } подносчика
   *[many] { $count } подносчиков
}
count-robots = { $count ->
    [one] { $count } робот
    [few] { $count } робота
   *[many] { $count } роботов
}
duration-seconds = { $count ->
    [one] { $count } секунду
    [few] { $count } секунды
   *[many] { $count } секунд
}
duration-minutes = { $count ->
    [one] { $count } минуту
    [few] { $count } минуты
   *[many] { $count } минут
}
unit-kg = кг

nav-main = Главное меню
nav-overview = Обзор
nav-imports = Загрузка данных
nav-plan = План
nav-workers = Работники
nav-review = Итоги сезона
nav-robots = Роботы
nav-pay = Оплата
nav-settings = Настройки
nav-people = Пользователи
nav-my-team = Моя бригада
log-out = Выйти

language = Язык
language-change = Сменить

log-in = Войти
login-name = Логин
login-password = Пароль
login-none = Нет логина? Его создаёт менеджер на странице «Пользователи» (или командой harvest user add).
login-enter-login = Введите логин.
login-invalid = Логин состоит только из букв, цифр и . _ @ - (не больше 64 знаков).
login-enter-password = Введите пароль.
login-wrong = Неверный логин или пароль.
login-too-many-here = Слишком много входов с этого адреса; попробуйте через { $wait }.
login-locked = Слишком много неудачных попыток для этого логина; попробуйте через { $wait }.
busy = Сервер занят; попробуйте через минуту.

password-change = Сменить пароль
password-current = Текущий пароль
password-new = Новый пароль
password-repeat = Новый пароль ещё раз
password-length = { $count ->
    [one] Не меньше { $count } знака.
   *[other] Не меньше { $count } знаков.
}
password-too-short = { $count ->
    [one] В пароле должен быть хотя бы { $count } знак.
    [few] В пароле должно быть не меньше { $count } знаков.
   *[many] В пароле должно быть не меньше { $count } знаков.
}
password-differ = Два новых пароля не совпадают; введите ещё раз.
password-wrong = Это не ваш текущий пароль.
password-locked = Слишком много неверных паролей; попробуйте через { $wait }.
password-changed = Пароль изменён.
password-sessions-ended = { $count ->
    [one] Вы вышли на всех других устройствах ({ $count } другой сеанс).
    [few] Вы вышли на всех других устройствах ({ $count } других сеанса).
   *[many] Вы вышли на всех других устройствах ({ $count } других сеансов).
}
password-logs-out = После смены пароля вы выйдете на всех других телефонах и компьютерах.

team-of = Бригада: { $leader }
team-pages = Страницы бригад
team-none-published = Ни один план ещё не опубликован.
team-chooser = Здесь бригадиры видят опубликованный план своей бригады. Откройте бригаду:
team-not-linked = Ваш логин ещё не связан с бригадиром; обратитесь к менеджеру.
team-none-for-date = План для вашей бригады на { $date } не опубликован.
team-none-yet = План для вашей бригады ещё не опубликован. Загляните позже.
team-saved-copy = сохранено в { $time } — может быть устаревшим
team-yesterday-link = Вчера: что собрала ваша бригада
team-split-failed = Не удалось рассчитать распределение подносчиков: { $why }
team-preparing = Готовится план поля для вашей бригады
team-working-transport = Рассчитывается вывоз лотков для вашей бригады

glance-heading = День коротко
glance-fields = { $count ->
    [one] Поле
   *[other] Поля
}
glance-start = Начало
glance-finish = ожидаемое окончание
glance-everyone-picks = собирают все, подносчиков нет.
glance-no-runners = Без подносчиков: каждый сборщик сам носит свои лотки.
glance-runs-trays = Лотки носят:
glance-not-ready = План поля (время окончания и кто носит лотки) ещё не готов.

transport-label = Вывоз лотков:
transport-by-manager = (выбрал менеджер).
transport-by-comparison = (рекомендовано сравнением вариантов вывоза).
transport-stale-note = Рассчитано до изменения состава бригады.
transport-not-compared = (по распределению подносчиков; варианты вывоза не сравнивались).
transport-pending = по распределению подносчиков
transport-when-ready = , когда будет готов план поля.
transport-self = каждый несёт сам
carrying-robots = { $count ->
    [one] { $count } робот возит лотки
    [few] { $count } робота возят лотки
   *[many] { $count } роботов возят лотки
}
carrying-self = Каждый сборщик сам носит свои лотки

plan-field-plan = План поля
plan-fields = Поля:
plan-status = { $status ->
    [draft] черновик
    [superseded] заменён
   *[published] опубликован
}
plan-expected-finish = Ожидаемое окончание:
plan-all-picking = (начало в { $start }; поле { $field }; собирают все: { $carrying }).
plan-all-pick-note = Ниже — план распределения для его сборщиков ({ $pickers }), без части подносчиков (модель поля планирует день только с подносчиками, поэтому плана, где собирают все, нет). Используйте его как порядок рядов: его время рассчитано с подносчиками; когда собирают все, ждите окончания, указанного выше (оценка сравнения вариантов вывоза).
plan-unplanned-note = Те, у кого «ряды не назначены», тоже собирают: дайте им следующие свободные ряды.
plan-with-split = (начало в { $start }; поле { $field }; { $runners ->
    [one] { $runners } подносчик
    [few] { $runners } подносчика
   *[many] { $runners } подносчиков
}, { $pickers ->
    [one] { $pickers } сборщик
    [few] { $pickers } сборщика
   *[many] { $pickers } сборщиков
}).
plan-stale = Состав бригады изменился после расчёта; этот план устарел.
plan-pickers-heading = Сборщики: где начать, затем каждый переход
plan-pickers-hint = Время — по часам, сбор начинается в { $start }; ряды считаются с 1; «ряды 3–4» — это проход между ними.
plan-rows = { $more ->
    [0] ряд { $rows }
   *[other] ряды { $rows }
}
plan-start-in = Начать: { $rows }
plan-done = Готово
plan-unplanned = Ряды не назначены: начинайте на следующих свободных рядах
plan-runners-heading = Подносчики: порядок сбора лотков
plan-as-filled = забирает лотки по мере заполнения
plan-pickup = { $picker }, лоток { $tray } · ряд { $row }
plan-who = Состав бригады
plan-role = { $role ->
    [runner] подносчик
   *[picker] сборщик
}

print-hint = Время — по часам, сбор начинается в { $start }; ряды считаются с 1. Каждый сборщик переходит на следующие ряды в указанное время.
print-picker = Сборщик
print-rows-from = Ряды по порядку, с (ч:мм)
print-nobody-runs = Подносчиков нет: { $carrying }. Ряды взяты из распределения для его сборщиков (модель поля планирует только с подносчиками); время окончания — из сравнения вариантов вывоза.
print-runner = Подносчик
print-trays = Лотки
print-pickups = Сбор
print-pickers = Сборщики
print-rows-served = Обслуживает ряды
print-sequence-hint = Порядок сбора лотков подносчиком: время, сборщик (×лотков, если несколько подряд), r = ряд.
print-where-else = Порядок сбора лотков каждым подносчиком, лоток за лотком, — на странице бригадира в телефоне (Harvest planner, «Моя бригада», { $date }); на этом листе — доля каждого подносчика.

yesterday = Вчера
yesterday-heading = Вчера: бригада { $leader }
yesterday-manager = Итоги дня всех бригад — на странице менеджера «Вчера».
yesterday-picked = { $date }: собрано { $picked } кг.
yesterday-picked-of = { $date }: собрано { $picked } кг из { $planned } кг по плану.
yesterday-last-tray = Последний лоток в { $time }.
yesterday-nobody = В тот день никто не сдал лоток за вашу бригаду.
yesterday-per-person = По людям
yesterday-caption = По людям (* часы оценены по сканам)
yesterday-name = Имя
yesterday-hours = Часы
yesterday-no-trays = Ещё ни один лоток не отсканирован.
yesterday-back = План вашей бригады

job-not-started = не начато
job-waiting = ждёт своей очереди
job-starting = начинается
job-steps = { $done } из { $total } { $unit ->
    [steps] шагов
    [team-day] прогонов бригадо-дней
   *[runs] прогонов
}
job-left = { $steps }, осталось { $left }
job-finished = готово
job-failed = не удалось: { $why }
jobs-finished = готово { $ended } из { $count }
jobs-now = сейчас { $running }
jobs-waiting = ждут: { $count }
left-seconds = около { $count } с
left-minutes = около { $count } мин
left-hours = около { $hours } ч { $minutes } мин
job-refresh = Обновить
job-announce-finished = готово; результат на странице.
job-announce-stopped = остановлено; причина на странице.

## The error page (its reason and message are English for now).
error-back = На главную страницу
error-log-in-again = Войти под другим именем
