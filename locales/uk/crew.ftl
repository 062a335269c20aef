## Harvest planner: українська.

language-name = Українська
decimal-separator = ,

date = { $weekday }, { $day } { $month } { $year } р.
weekday-1 = понеділок
weekday-2 = вівторок
weekday-3 = середа
weekday-4 = четвер
weekday-5 = пʼятниця
weekday-6 = субота
weekday-7 = неділя
month-1 = січня
month-2 = лютого
month-3 = березня
month-4 = квітня
month-5 = травня
month-6 = червня
month-7 = липня
month-8 = серпня
month-9 = вересня
month-10 = жовтня
month-11 = листопада
month-12 = грудня

count-workers = { $count ->
    [one] { $count } працівник
    [few] { $count } працівники
   *[many] { $count } працівників
}
count-runners = { $count ->
    [one] { $count } підносник
    [few] { $count } підносники
   *[many] { $count } підносників
}
count-robots = { $count ->
    [one] { $count } робот
    [few] { $count } роботи
   *[many] { $count } роботів
}
duration-seconds = { $count ->
    [one] { $count } секунду
    [few] { $count } секунди
   *[many] { $count } секунд
}
duration-minutes = { $count ->
    [one] { $count } хвилину
    [few] { $count } хвилини
   *[many] { $count } хвилин
}
unit-kg = кг

nav-main = Головне меню
nav-overview = Огляд
nav-imports = Завантаження даних
nav-plan = План
nav-workers = Працівники
nav-review = Підсумки сезону
nav-robots = Роботи
nav-pay = Оплата
nav-settings = Налаштування
nav-people = Користувачі
nav-my-team = Моя бригада
log-out = Вийти

language = Мова
language-change = Змінити

log-in = Увійти
login-name = Логін
login-password = Пароль
login-none = Немає логіна? Його створює менеджер на сторінці «Користувачі» (або командою harvest user add).
login-enter-login = Введіть логін.
login-invalid = Логін складається лише з літер, цифр і . _ @ - (не більше 64 знаків).
login-enter-password = Введіть пароль.
login-wrong = Неправильний логін або пароль.
login-too-many-here = Забагато входів з цієї адреси; спробуйте через { $wait }.
login-locked = Забагато невдалих спроб для цього логіна; спробуйте через { $wait }.
busy = Сервер зайнятий; спробуйте за хвилину.

password-change = Змінити пароль
password-current = Поточний пароль
password-new = Новий пароль
password-repeat = Новий пароль ще раз
password-length = { $count ->
    [one] Щонайменше { $count } знак.
    [few] Щонайменше { $count } знаки.
   *[many] Щонайменше { $count } знаків.
}
password-too-short = { $count ->
    [one] Пароль має містити щонайменше { $count } знак.
    [few] Пароль має містити щонайменше { $count } знаки.
   *[many] Пароль має містити щонайменше { $count } знаків.
}
password-differ = Два нові паролі не збігаються; введіть ще раз.
password-wrong = Це не ваш поточний пароль.
password-locked = Забагато неправильних паролів; спробуйте через { $wait }.
password-changed = Пароль змінено.
password-sessions-ended = { $count ->
    [one] Ви вийшли на всіх інших пристроях ({ $count } інший сеанс).
    [few] Ви вийшли на всіх інших пристроях ({ $count } інші сеанси).
   *[many] Ви вийшли на всіх інших пристроях ({ $count } інших сеансів).
}
password-logs-out = Після зміни пароля ви вийдете на всіх інших телефонах і компʼютерах.

team-of = Бригада: { $leader }
team-pages = Сторінки бригад
team-none-published = Жодного плану ще не опубліковано.
team-chooser = Тут бригадири бачать опублікований план своєї бригади. Відкрийте бригаду:
team-not-linked = Ваш логін ще не повʼязаний з бригадиром; зверніться до менеджера.
team-none-for-date = План для вашої бригади на { $date } не опубліковано.
team-none-yet = План для вашої бригади ще не опубліковано. Загляньте пізніше.
team-saved-copy = збережено о { $time } — може бути застарілим
team-yesterday-link = Учора: що зібрала ваша бригада
team-split-failed = Не вдалося розрахувати розподіл підносників: { $why }
team-preparing = Готується план поля для вашої бригади
team-working-transport = Розраховується вивезення лотків для вашої бригади

glance-heading = День коротко
glance-fields = { $count ->
    [one] Поле
   *[other] Поля
}
glance-start = Початок
glance-finish = очікуване завершення
glance-everyone-picks = збирають усі, підносників немає.
glance-no-runners = Без підносників: кожен збирач сам носить свої лотки.
glance-runs-trays = Лотки носять:
glance-not-ready = План поля (час завершення і хто носить лотки) ще не готовий.

transport-label = Вивезення лотків:
transport-by-manager = (обрав менеджер).
transport-by-comparison = (рекомендовано порівнянням варіантів вивезення).
transport-stale-note = Розраховано до зміни складу бригади.
transport-not-compared = (за розподілом підносників; варіанти вивезення не порівнювалися).
transport-pending = за розподілом підносників
transport-when-ready = , коли буде готовий план поля.
transport-self = кожен несе сам
carrying-robots = { $count ->
    [one] { $count } робот возить лотки
    [few] { $count } роботи возять лотки
   *[many] { $count } роботів возять лотки
}
carrying-self = Кожен збирач сам носить свої лотки

plan-field-plan = План поля
plan-fields = Поля:
plan-status = { $status ->
    [draft] чернетка
    [superseded] замінений
   *[published] опублікований
}
plan-expected-finish = Очікуване завершення:
plan-all-picking = (початок о { $start }; поле { $field }; збирають усі: { $carrying }).
plan-all-pick-note = Нижче — план розподілу для його збирачів ({ $pickers }), без частини підносників (модель поля планує день лише з підносниками, тому плану, де збирають усі, немає). Використовуйте його як порядок рядів: його час розраховано з підносниками; коли збирають усі, чекайте завершення, вказаного вище (оцінка порівняння варіантів вивезення).
plan-unplanned-note = Ті, у кого «ряди не призначено», теж збирають: дайте їм наступні вільні ряди.
plan-with-split = (початок о { $start }; поле { $field }; { $runners ->
    [one] { $runners } підносник
    [few] { $runners } підносники
   *[many] { $runners } підносників
}, { $pickers ->
    [one] { $pickers } збирач
    [few] { $pickers } збирачі
   *[many] { $pickers } збирачів
}).
plan-stale = Склад бригади змінився після розрахунку; цей план застарів.
plan-pickers-heading = Збирачі: де почати, потім кожен перехід
plan-pickers-hint = Час — за годинником, збір починається о { $start }; ряди рахуються з 1; «ряди 3–4» — це прохід між ними.
plan-rows = { $more ->
    [0] ряд { $rows }
   *[other] ряди { $rows }
}
plan-start-in = Почати: { $rows }
plan-done = Готово
plan-unplanned = Ряди не призначено: починайте на наступних вільних рядах
plan-runners-heading = Підносники: порядок збору лотків
plan-as-filled = забирає лотки в міру заповнення
plan-pickup = { $picker }, лоток { $tray } · ряд { $row }
plan-who = Склад бригади
plan-role = { $role ->
    [runner] підносник
   *[picker] збирач
}

print-hint = Час — за годинником, збір починається о { $start }; ряди рахуються з 1. Кожен збирач переходить на наступні ряди у вказаний час.
print-picker = Збирач
print-rows-from = Ряди по черзі, з (год:хв)
print-nobody-runs = Підносників немає: { $carrying }. Ряди взято з розподілу для його збирачів (модель поля планує лише з підносниками); час завершення — з порівняння варіантів вивезення.
print-runner = Підносник
print-trays = Лотки
print-pickups = Збір
print-pickers = Збирачі
print-rows-served = Обслуговує ряди
print-sequence-hint = Порядок збору лотків підносником: час, збирач (×лотків, якщо кілька поспіль), r = ряд.
print-where-else = Порядок збору лотків кожним підносником, лоток за лотком, — на сторінці бригадира в телефоні (Harvest planner, «Моя бригада», { $date }); на цьому аркуші — частка кожного підносника.

yesterday = Учора
yesterday-heading = Учора: бригада { $leader }
yesterday-manager = Підсумки дня всіх бригад — на сторінці менеджера «Учора».
yesterday-picked = { $date }: зібрано { $picked } кг.
yesterday-picked-of = { $date }: зібрано { $picked } кг із { $planned } кг за планом.
yesterday-last-tray = Останній лоток о { $time }.
yesterday-nobody = Того дня ніхто не здав лоток за вашу бригаду.
yesterday-per-person = По людях
yesterday-caption = По людях (* години оцінено за сканами)
yesterday-name = Імʼя
yesterday-hours = Години
yesterday-no-trays = Ще жоден лоток не відскановано.
yesterday-back = План вашої бригади

job-not-started = не розпочато
job-waiting = чекає своєї черги
job-starting = починається
job-steps = { $done } з { $total } { $unit ->
    [steps] кроків
    [team-day] прогонів бригадо-днів
   *[runs] прогонів
}
job-left = { $steps }, лишилося { $left }
job-finished = готово
job-failed = не вдалося: { $why }
jobs-finished = готово { $ended } з { $count }
jobs-now = зараз { $running }
jobs-waiting = чекають: { $count }
left-seconds = близько { $count } с
left-minutes = близько { $count } хв
left-hours = близько { $hours } год { $minutes } хв
job-refresh = Оновити
job-announce-finished = готово; результат на сторінці.
job-announce-stopped = зупинено; причина на сторінці.

## The error page (its reason and message are English for now).
error-back = На головну сторінку
error-log-in-again = Увійти під іншим іменем
