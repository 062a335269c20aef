## Harvest planner: română.

language-name = Română
decimal-separator = ,

date = { $weekday }, { $day } { $month } { $year }
weekday-1 = luni
weekday-2 = marți
weekday-3 = miercuri
weekday-4 = joi
weekday-5 = vineri
weekday-6 = sâmbătă
weekday-7 = duminică
month-1 = ianuarie
month-2 = februarie
month-3 = martie
month-4 = aprilie
month-5 = mai
month-6 = iunie
month-7 = iulie
month-8 = august
month-9 = septembrie
month-10 = octombrie
month-11 = noiembrie
month-12 = decembrie

count-workers = { $count ->
    [one] { $count } muncitor
    [few] { $count } muncitori
   *[other] { $count } de muncitori
}
count-runners = { $count ->
    [one] { $count } cărăuș
    [few] { $count } cărăuși
   *[other] { $count } de cărăuși
}
count-robots = { $count ->
    [one] { $count } robot
    [few] { $count } roboți
   *[other] { $count } de roboți
}
duration-seconds = { $count ->
    [one] { $count } secundă
    [few] { $count } secunde
   *[other] { $count } de secunde
}
duration-minutes = { $count ->
    [one] { $count } minut
    [few] { $count } minute
   *[other] { $count } de minute
}
unit-kg = kg

nav-main = Meniul principal
nav-overview = Privire de ansamblu
nav-imports = Importuri
nav-plan = Plan
nav-workers = Muncitori
nav-review = Bilanțul sezonului
nav-robots = Roboți
nav-pay = Plată
nav-settings = Setări
nav-people = Utilizatori
nav-my-team = Echipa mea
log-out = Ieșire

language = Limba
language-change = Schimbă

log-in = Intrare
login-name = Utilizator
login-password = Parolă
login-none = Nu aveți cont? Un manager îl adaugă pe pagina „Utilizatori” (sau cu harvest user add).
login-enter-login = Introduceți numele de utilizator.
login-invalid = Numele de utilizator are doar litere, cifre și . _ @ - (cel mult 64).
login-enter-password = Introduceți parola.
login-wrong = Nume de utilizator sau parolă greșită.
login-too-many-here = Prea multe intrări de la această adresă; încercați din nou peste { $wait }.
login-locked = Prea multe încercări eșuate pentru acest cont; încercați din nou peste { $wait }.
busy = Serverul este ocupat; încercați din nou într-o clipă.

password-change = Schimbă-mi parola
password-current = Parola actuală
password-new = Parola nouă
password-repeat = Parola nouă din nou
password-length = { $count ->
    [one] Cel puțin { $count } caracter.
    [few] Cel puțin { $count } caractere.
   *[other] Cel puțin { $count } de caractere.
}
password-too-short = { $count ->
    [one] O parolă are cel puțin { $count } caracter.
    [few] O parolă are cel puțin { $count } caractere.
   *[other] O parolă are cel puțin { $count } de caractere.
}
password-differ = Cele două parole noi diferă; introduceți-o din nou.
password-wrong = Aceasta nu este parola dumneavoastră actuală.
password-locked = Prea multe parole actuale greșite; încercați din nou peste { $wait }.
password-changed = Parola a fost schimbată.
password-sessions-ended = { $count ->
    [one] Ați fost deconectat peste tot în altă parte ({ $count } altă sesiune).
    [few] Ați fost deconectat peste tot în altă parte ({ $count } alte sesiuni).
   *[other] Ați fost deconectat peste tot în altă parte ({ $count } de alte sesiuni).
}
password-logs-out = Schimbarea parolei vă deconectează de pe orice alt telefon sau calculator.

team-of = Echipa: { $leader }
team-pages = Paginile echipelor
team-none-published = Niciun plan nu a fost publicat încă.
team-chooser = Aici șefii de echipă văd planul publicat al echipei lor. Deschideți o echipă:
team-not-linked = Contul dumneavoastră nu este încă legat de un șef de echipă; întrebați managerul.
team-none-for-date = Niciun plan pentru echipa dumneavoastră nu a fost publicat pentru { $date }.
team-none-yet = Niciun plan pentru echipa dumneavoastră nu a fost publicat încă. Reveniți mai târziu.
team-saved-copy = salvat la { $time } — poate fi depășit
team-yesterday-link = Ieri: ce a cules echipa dumneavoastră
team-split-failed = Împărțirea pe cărăuși nu a putut fi simulată: { $why }
team-preparing = Se pregătește planul de câmp al echipei dumneavoastră
team-working-transport = Se calculează transportul lăzilor pentru echipa dumneavoastră

glance-heading = Ziua pe scurt
glance-fields = { $count ->
    [one] Câmpul
   *[other] Câmpurile
}
glance-start = Început
glance-finish = terminare estimată
glance-everyone-picks = culeg toți, nu cară nimeni.
glance-no-runners = Fără cărăuși: fiecare culegător își duce singur lăzile.
glance-runs-trays = Duc lăzile:
glance-not-ready = Planul de câmp (ora de terminare și cine cară) nu este gata încă.

transport-label = Transportul lăzilor:
transport-by-manager = (ales de manager).
transport-by-comparison = (recomandat de comparația transportului).
transport-stale-note = A fost calculat înainte ca echipa să se schimbe.
transport-not-compared = (împărțirea pe cărăuși; transportul nu a fost comparat).
transport-pending = al împărțirii pe cărăuși
transport-when-ready = , când planul de câmp este gata.
transport-self = fiecare își duce singur
carrying-robots = { $count ->
    [one] { $count } robot duce lăzile
    [few] { $count } roboți duc lăzile
   *[other] { $count } de roboți duc lăzile
}
carrying-self = Fiecare culegător își duce singur lăzile

plan-field-plan = Planul de câmp
plan-fields = Câmpuri:
plan-status = { $status ->
    [draft] ciornă
    [superseded] înlocuit
   *[published] publicat
}
plan-expected-finish = Terminare estimată:
plan-all-picking = (început la { $start }; câmpul { $field }; culeg toți: { $carrying }).
plan-all-pick-note = Rândurile de mai jos sunt planul împărțirii pentru culegătorii ei ({ $pickers }), fără partea cărăușilor (simulatorul de câmp planifică o zi doar cu cărăuși, deci nu are un plan în care culeg toți). Folosiți-l ca ordine a rândurilor: orele lui presupun cărăuși; când culeg toți, așteptați terminarea de mai sus (estimarea comparației transportului).
plan-unplanned-note = Cei marcați „fără rânduri planificate” culeg și ei: dați-le următoarele rânduri libere.
plan-with-split = (început la { $start }; câmpul { $field }; { $runners ->
    [one] { $runners } cărăuș
    [few] { $runners } cărăuși
   *[other] { $runners } de cărăuși
}, { $pickers ->
    [one] { $pickers } culegător
    [few] { $pickers } culegători
   *[other] { $pickers } de culegători
}).
plan-stale = Echipa s-a schimbat de la simularea acestei împărțiri; este depășită.
plan-pickers-heading = Culegători: unde încep, apoi fiecare mutare
plan-pickers-hint = Orele sunt ale ceasului, culesul începe la { $start }; rândurile se numără de la 1; „rândurile 3–4” înseamnă culoarul dintre ele.
plan-rows = { $more ->
    [0] rândul { $rows }
   *[other] rândurile { $rows }
}
plan-start-in = Începeți: { $rows }
plan-done = Gata
plan-unplanned = Fără rânduri planificate: începeți pe următoarele rânduri libere
plan-runners-heading = Cărăuși: ridicări în ordine
plan-as-filled = ia lăzile pe măsură ce culegătorii le umplu
plan-pickup = { $picker }, lada { $tray } · rândul { $row }
plan-who = Cine este în echipă
plan-role = { $role ->
    [runner] cărăuș
   *[picker] culegător
}

print-hint = Orele sunt ale ceasului, culesul începe la { $start }; rândurile se numără de la 1. Fiecare culegător trece la rândurile următoare la ora dată.
print-picker = Culegător
print-rows-from = Rânduri în ordine, de la (h:mm)
print-nobody-runs = Nu cară nimeni: { $carrying }. Rândurile sunt ale împărțirii pentru culegătorii ei (simulatorul de câmp planifică doar cu cărăuși); terminarea este a comparației transportului.
print-runner = Cărăuș
print-trays = Lăzi
print-pickups = Ridicări
print-pickers = Culegători
print-rows-served = Rânduri deservite
print-sequence-hint = Ridicările unui cărăuș în ordine: ora, culegătorul (×lăzi când sunt mai multe la rând), r = rând.
print-where-else = Ridicările fiecărui cărăuș în ordine, ladă cu ladă, sunt pe pagina de telefon a șefului de echipă (Harvest planner, „Echipa mea”, { $date }); această foaie dă partea fiecărui cărăuș.

yesterday = Ieri
yesterday-heading = Ieri: echipa lui { $leader }
yesterday-manager = Ziua de după a fiecărei echipe este pe pagina „Ieri” a managerului.
yesterday-picked = { $date }: { $picked } kg culese.
yesterday-picked-of = { $date }: { $picked } kg culese din { $planned } kg planificate.
yesterday-last-tray = Ultima ladă la { $time }.
yesterday-nobody = Nimeni nu a scanat o ladă pentru echipa dumneavoastră în acea zi.
yesterday-per-person = Pe persoană
yesterday-caption = Pe persoană (* ore estimate din scanări)
yesterday-name = Nume
yesterday-hours = Ore
yesterday-no-trays = Nu a fost scanată încă nicio ladă.
yesterday-back = Planul echipei dumneavoastră

job-not-started = neînceput
job-waiting = își așteaptă rândul
job-starting = începe
job-steps = { $done } din { $total } { $unit ->
    [steps] pași
    [team-day] rulări de zile-echipă
   *[runs] rulări
}
job-left = { $steps }, mai rămân { $left }
job-finished = gata
job-failed = eșuat: { $why }
jobs-finished = { $ended } din { $count } gata
jobs-now = acum { $running }
jobs-waiting = { $count } în așteptare
left-seconds = cam { $count } s
left-minutes = cam { $count } min
left-hours = cam { $hours } h { $minutes } min
job-refresh = Reîmprospătează
job-announce-finished = gata; rezultatul este pe pagină.
job-announce-stopped = oprit; pagina spune de ce.

## The error page (its reason and message are English for now).
error-back = Înapoi la pagina de start
error-log-in-again = Autentificare ca altă persoană
