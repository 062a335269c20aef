## Harvest planner: polski.

language-name = Polski
decimal-separator = ,

date = { $weekday }, { $day } { $month } { $year }
weekday-1 = poniedziałek
weekday-2 = wtorek
weekday-3 = środa
weekday-4 = czwartek
weekday-5 = piątek
weekday-6 = sobota
weekday-7 = niedziela
month-1 = stycznia
month-2 = lutego
month-3 = marca
month-4 = kwietnia
month-5 = maja
month-6 = czerwca
month-7 = lipca
month-8 = sierpnia
month-9 = września
month-10 = października
month-11 = listopada
month-12 = grudnia

count-workers = { $count ->
    [one] { $count } pracownik
    [few] { $count } pracownicy
   *[many] { $count } pracowników
}
count-runners = { $count ->
    [one] { $count } tragarz
    [few] { $count } tragarze
   *[many] { $count } tragarzy
}
count-robots = { $count ->
    [one] { $count } robot
    [few] { $count } roboty
   *[many] { $count } robotów
}
duration-seconds = { $count ->
    [one] { $count } sekundę
    [few] { $count } sekundy
   *[many] { $count } sekund
}
duration-minutes = { $count ->
    [one] { $count } minutę
    [few] { $count } minuty
   *[many] { $count } minut
}
unit-kg = kg

nav-main = Menu główne
nav-overview = Przegląd
nav-imports = Import danych
nav-plan = Plan
nav-workers = Pracownicy
nav-review = Podsumowanie sezonu
nav-robots = Roboty
nav-pay = Wypłaty
nav-settings = Ustawienia
nav-people = Użytkownicy
nav-my-team = Moja brygada
log-out = Wyloguj

language = Język
language-change = Zmień

log-in = Zaloguj
login-name = Login
login-password = Hasło
login-none = Nie masz loginu? Kierownik dodaje go na stronie „Użytkownicy” (lub poleceniem harvest user add).
login-enter-login = Wpisz login.
login-invalid = Login zawiera tylko litery, cyfry i . _ @ - (najwyżej 64 znaki).
login-enter-password = Wpisz hasło.
login-wrong = Błędny login lub hasło.
login-too-many-here = Za dużo logowań z tego adresu; spróbuj za { $wait }.
login-locked = Za dużo nieudanych prób dla tego loginu; spróbuj za { $wait }.
busy = Serwer jest zajęty; spróbuj za chwilę.

password-change = Zmień hasło
password-current = Obecne hasło
password-new = Nowe hasło
password-repeat = Nowe hasło jeszcze raz
password-length = { $count ->
    [one] Co najmniej { $count } znak.
    [few] Co najmniej { $count } znaki.
   *[many] Co najmniej { $count } znaków.
}
password-too-short = { $count ->
    [one] Hasło ma co najmniej { $count } znak.
    [few] Hasło ma co najmniej { $count } znaki.
   *[many] Hasło ma co najmniej { $count } znaków.
}
password-differ = Dwa nowe hasła się różnią; wpisz je jeszcze raz.
password-wrong = To nie jest twoje obecne hasło.
password-locked = Za dużo błędnych haseł; spróbuj za { $wait }.
password-changed = Hasło zostało zmienione.
password-sessions-ended = { $count ->
    [one] Wylogowano cię na wszystkich innych urządzeniach ({ $count } inna sesja).
    [few] Wylogowano cię na wszystkich innych urządzeniach ({ $count } inne sesje).
   *[many] Wylogowano cię na wszystkich innych urządzeniach ({ $count } innych sesji).
}
password-logs-out = Zmiana hasła wyloguje cię na wszystkich innych telefonach i komputerach.

team-of = Brygada: { $leader }
team-pages = Strony brygad
team-none-published = Nie opublikowano jeszcze żadnego planu.
team-chooser = Tu brygadziści widzą opublikowany plan swojej brygady. Otwórz brygadę:
team-not-linked = Twój login nie jest jeszcze połączony z brygadzistą; zapytaj kierownika.
team-none-for-date = Plan dla twojej brygady na { $date } nie został opublikowany.
team-none-yet = Plan dla twojej brygady nie został jeszcze opublikowany. Sprawdź później.
team-saved-copy = zapisano o { $time } — może być nieaktualne
team-yesterday-link = Wczoraj: co zebrała twoja brygada
team-split-failed = Nie udało się obliczyć podziału na tragarzy: { $why }
team-preparing = Przygotowywanie planu pola dla twojej brygady
team-working-transport = Obliczanie wywozu skrzynek dla twojej brygady

glance-heading = Dzień w skrócie
glance-fields = { $count ->
    [one] Pole
   *[other] Pola
}
glance-start = Start
glance-finish = przewidywany koniec
glance-everyone-picks = wszyscy zbierają, nikt nie nosi.
glance-no-runners = Bez tragarzy: każdy zbieracz nosi własne skrzynki.
glance-runs-trays = Skrzynki noszą:
glance-not-ready = Plan pola (godzina końca i kto nosi skrzynki) nie jest jeszcze gotowy.

transport-label = Wywóz skrzynek:
transport-by-manager = (wybrał kierownik).
transport-by-comparison = (zalecany przez porównanie wariantów wywozu).
transport-stale-note = Obliczono przed zmianą składu brygady.
transport-not-compared = (według podziału na tragarzy; warianty wywozu nie były porównane).
transport-pending = według podziału na tragarzy
transport-when-ready = , gdy plan pola będzie gotowy.
transport-self = każdy nosi sam
carrying-robots = { $count ->
    [one] { $count } robot wozi skrzynki
    [few] { $count } roboty wożą skrzynki
   *[many] { $count } robotów wozi skrzynki
}
carrying-self = Każdy zbieracz nosi własne skrzynki

plan-field-plan = Plan pola
plan-fields = Pola:
plan-status = { $status ->
    [draft] szkic
    [superseded] zastąpiony
   *[published] opublikowany
}
plan-expected-finish = Przewidywany koniec:
plan-all-picking = (start o { $start }; pole { $field }; zbierają wszyscy: { $carrying }).
plan-all-pick-note = Poniżej jest plan podziału dla jego zbieraczy ({ $pickers }), bez części tragarzy (model pola planuje dzień tylko z tragarzami, więc nie ma planu, w którym wszyscy zbierają). Traktuj go jako kolejność rzędów: jego godziny zakładają tragarzy; gdy zbierają wszyscy, oczekuj końca podanego wyżej (szacunek z porównania wariantów wywozu).
plan-unplanned-note = Osoby oznaczone „bez przydzielonych rzędów” też zbierają: daj im kolejne wolne rzędy.
plan-with-split = (start o { $start }; pole { $field }; { $runners ->
    [one] { $runners } tragarz
    [few] { $runners } tragarze
   *[many] { $runners } tragarzy
}, { $pickers ->
    [one] { $pickers } zbieracz
    [few] { $pickers } zbieracze
   *[many] { $pickers } zbieraczy
}).
plan-stale = Skład brygady zmienił się od obliczenia; ten plan jest nieaktualny.
plan-pickers-heading = Zbieracze: gdzie zacząć, potem każde przejście
plan-pickers-hint = Godziny są zegarowe, zbiór od { $start }; rzędy liczone od 1; „rzędy 3–4” to przejście między nimi.
plan-rows = { $more ->
    [0] rząd { $rows }
   *[other] rzędy { $rows }
}
plan-start-in = Zacznij: { $rows }
plan-done = Koniec
plan-unplanned = Bez przydzielonych rzędów: zacznij od kolejnych wolnych rzędów
plan-runners-heading = Tragarze: odbiory po kolei
plan-as-filled = odbiera skrzynki, gdy zbieracze je napełnią
plan-pickup = { $picker }, skrzynka { $tray } · rząd { $row }
plan-who = Skład brygady
plan-role = { $role ->
    [runner] tragarz
   *[picker] zbieracz
}

print-hint = Godziny są zegarowe, zbiór od { $start }; rzędy liczone od 1. Każdy zbieracz przechodzi do kolejnych rzędów o podanej godzinie.
print-picker = Zbieracz
print-rows-from = Rzędy po kolei, od (g:mm)
print-nobody-runs = Nikt nie nosi: { $carrying }. Rzędy pochodzą z podziału dla jego zbieraczy (model pola planuje tylko z tragarzami); koniec pochodzi z porównania wariantów wywozu.
print-runner = Tragarz
print-trays = Skrzynki
print-pickups = Odbiory
print-pickers = Zbieracze
print-rows-served = Obsługiwane rzędy
print-sequence-hint = Odbiory tragarza po kolei: godzina, zbieracz (×skrzynek, gdy kilka z rzędu), r = rząd.
print-where-else = Odbiory każdego tragarza po kolei, skrzynka po skrzynce, są na stronie brygadzisty w telefonie (Harvest planner, „Moja brygada”, { $date }); ten arkusz podaje udział każdego tragarza.

yesterday = Wczoraj
yesterday-heading = Wczoraj: brygada { $leader }
yesterday-manager = Podsumowanie dnia wszystkich brygad jest na stronie kierownika „Wczoraj”.
yesterday-picked = { $date }: zebrano { $picked } kg.
yesterday-picked-of = { $date }: zebrano { $picked } kg z { $planned } kg planu.
yesterday-last-tray = Ostatnia skrzynka o { $time }.
yesterday-nobody = Tego dnia nikt nie oddał skrzynki dla twojej brygady.
yesterday-per-person = Na osobę
yesterday-caption = Na osobę (* godziny oszacowane ze skanów)
yesterday-name = Imię
yesterday-hours = Godziny
yesterday-no-trays = Nie zeskanowano jeszcze żadnej skrzynki.
yesterday-back = Plan twojej brygady

job-not-started = nie rozpoczęte
job-waiting = czeka na swoją kolej
job-starting = rozpoczyna się
job-steps = { $done } z { $total } { $unit ->
    [steps] kroków
    [team-day] przebiegów dni brygad
   *[runs] przebiegów
}
job-left = { $steps }, zostało { $left }
job-finished = gotowe
job-failed = nie powiodło się: { $why }
jobs-finished = gotowe { $ended } z { $count }
jobs-now = teraz { $running }
jobs-waiting = czeka: { $count }
left-seconds = około { $count } s
left-minutes = około { $count } min
left-hours = około { $hours } godz. { $minutes } min
job-refresh = Odśwież
job-announce-finished = gotowe; wynik jest na stronie.
job-announce-stopped = przerwane; strona podaje powód.

## The error page (its reason and message are English for now).
error-back = Powrót do strony startowej
error-log-in-again = Zaloguj się jako ktoś inny
