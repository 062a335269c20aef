## Harvest planner: español.

language-name = Español
decimal-separator = ,

date = { $weekday }, { $day } de { $month } de { $year }
weekday-1 = lunes
weekday-2 = martes
weekday-3 = miércoles
weekday-4 = jueves
weekday-5 = viernes
weekday-6 = sábado
weekday-7 = domingo
month-1 = enero
month-2 = febrero
month-3 = marzo
month-4 = abril
month-5 = mayo
month-6 = junio
month-7 = julio
month-8 = agosto
month-9 = septiembre
month-10 = octubre
month-11 = noviembre
month-12 = diciembre

count-workers = { $count ->
    [one] { $count } trabajador
   *[other] { $count } trabajadores
}
count-runners = { $count ->
    [one] { $count } acarreador
   *[other] { $count } acarreadores
}
count-robots = { $count ->
    [one] { $count } robot
   *[other] { $count } robots
}
duration-seconds = { $count ->
    [one] { $count } segundo
   *[other] { $count } segundos
}
duration-minutes = { $count ->
    [one] { $count } minuto
   *[other] { $count } minutos
}
unit-kg = kg

nav-main = Menú principal
nav-overview = Resumen
nav-imports = Importaciones
nav-plan = Plan
nav-workers = Trabajadores
nav-review = Balance de la temporada
nav-robots = Robots
nav-pay = Pagos
nav-settings = Ajustes
nav-people = Usuarios
nav-my-team = Mi cuadrilla
log-out = Salir

language = Idioma
language-change = Cambiar

log-in = Entrar
login-name = Usuario
login-password = Contraseña
login-none = ¿Aún no tiene usuario? Un encargado lo crea en la página «Usuarios» (o con harvest user add).
login-enter-login = Escriba su usuario.
login-invalid = Un usuario solo tiene letras, cifras y . _ @ - (64 como máximo).
login-enter-password = Escriba su contraseña.
login-wrong = Usuario o contraseña incorrectos.
login-too-many-here = Demasiados accesos desde esta dirección; inténtelo de nuevo dentro de { $wait }.
login-locked = Demasiados intentos fallidos con este usuario; inténtelo de nuevo dentro de { $wait }.
busy = El servidor está ocupado; inténtelo de nuevo en un momento.

password-change = Cambiar mi contraseña
password-current = Contraseña actual
password-new = Contraseña nueva
password-repeat = Repita la contraseña nueva
password-length = { $count ->
    [one] Al menos { $count } carácter.
   *[other] Al menos { $count } caracteres.
}
password-too-short = { $count ->
    [one] Una contraseña tiene al menos { $count } carácter.
   *[other] Una contraseña tiene al menos { $count } caracteres.
}
password-differ = Las dos contraseñas nuevas no coinciden; escríbala de nuevo.
password-wrong = Esta no es su contraseña actual.
password-locked = Demasiadas contraseñas actuales incorrectas; inténtelo de nuevo dentro de { $wait }.
password-changed = Su contraseña ha cambiado.
password-sessions-ended = { $count ->
    [one] Se ha cerrado su sesión en todos los demás sitios ({ $count } otra sesión).
   *[other] Se ha cerrado su sesión en todos los demás sitios ({ $count } otras sesiones).
}
password-logs-out = Al cambiarla se cierra su sesión en cualquier otro teléfono u ordenador.

team-of = Cuadrilla de { $leader }
team-pages = Páginas de las cuadrillas
team-none-published = Todavía no se ha publicado ningún plan.
team-chooser = Aquí los capataces ven el plan publicado de su cuadrilla. Abra una cuadrilla:
team-not-linked = Su usuario aún no está vinculado a un capataz; pregunte al encargado.
team-none-for-date = No se ha publicado ningún plan de su cuadrilla para el { $date }.
team-none-yet = Todavía no se ha publicado ningún plan de su cuadrilla. Vuelva a mirar más tarde.
team-saved-copy = guardado a las { $time }; puede no estar al día
team-yesterday-link = Ayer: lo que recogió su cuadrilla
team-split-failed = No se pudo simular el reparto de acarreadores: { $why }
team-preparing = Preparando el plan de campo de su cuadrilla
team-working-transport = Calculando el transporte de cajas de su cuadrilla

glance-heading = El día de un vistazo
glance-fields = { $count ->
    [one] Campo
   *[other] Campos
}
glance-start = Inicio
glance-finish = fin previsto
glance-everyone-picks = todos recogen, nadie acarrea.
glance-no-runners = Sin acarreadores: cada recolector lleva sus propias cajas.
glance-runs-trays = Llevan las cajas:
glance-not-ready = El plan de campo (hora de fin y quién acarrea) aún no está listo.

transport-label = Transporte de cajas:
transport-by-manager = (elegido por el encargado).
transport-by-comparison = (recomendado por la comparación de transporte).
transport-stale-note = Se calculó antes de que cambiara la cuadrilla.
transport-not-compared = (el reparto de acarreadores; el transporte no se ha comparado).
transport-pending = el del reparto de acarreadores
transport-when-ready = , cuando el plan de campo esté listo.
transport-self = cada uno lleva lo suyo
carrying-robots = { $count ->
    [one] { $count } robot lleva las cajas
   *[other] { $count } robots llevan las cajas
}
carrying-self = Cada recolector lleva sus propias cajas

plan-field-plan = Plan de campo
plan-fields = Campos:
plan-status = { $status ->
    [draft] borrador
    [superseded] sustituido
   *[published] publicado
}
plan-expected-finish = Fin previsto:
plan-all-picking = (inicio a las { $start }; campo { $field }; recogen todos: { $carrying }).
plan-all-pick-note = Las filas de abajo son el plan del reparto para sus recolectores ({ $pickers }), sin la parte de los acarreadores (el simulador de campo solo planifica días con acarreadores, así que no tiene un plan en el que recojan todos). Úselo como orden de las filas: sus horas cuentan con acarreadores; si recogen todos, espere el fin indicado arriba (la estimación de la comparación de transporte).
plan-unplanned-note = Los marcados «sin filas planificadas» también recogen: deles las siguientes filas libres.
plan-with-split = (inicio a las { $start }; campo { $field }; { $runners ->
    [one] { $runners } acarreador
   *[other] { $runners } acarreadores
}, { $pickers ->
    [one] { $pickers } recolector
   *[other] { $pickers } recolectores
}).
plan-stale = La cuadrilla ha cambiado desde que se simuló este reparto; está desfasado.
plan-pickers-heading = Recolectores: dónde empezar y cada cambio
plan-pickers-hint = Las horas son de reloj, la recogida empieza a las { $start }; las filas se cuentan desde 1; «filas 3–4» es el pasillo entre ellas.
plan-rows = { $more ->
    [0] fila { $rows }
   *[other] filas { $rows }
}
plan-start-in = Empezar: { $rows }
plan-done = Fin
plan-unplanned = Sin filas planificadas: empiece en las siguientes filas libres
plan-runners-heading = Acarreadores: recogidas en orden
plan-as-filled = recoge las cajas según los recolectores las llenan
plan-pickup = { $picker }, caja { $tray } · fila { $row }
plan-who = Quién está en la cuadrilla
plan-role = { $role ->
    [runner] acarreador
   *[picker] recolector
}

print-hint = Las horas son de reloj, la recogida empieza a las { $start }; las filas se cuentan desde 1. Cada recolector pasa a las filas siguientes a la hora indicada.
print-picker = Recolector
print-rows-from = Filas en orden, desde (h:mm)
print-nobody-runs = Nadie acarrea: { $carrying }. Las filas son las del reparto para sus recolectores (el simulador de campo solo planifica con acarreadores); el fin es el de la comparación de transporte.
print-runner = Acarreador
print-trays = Cajas
print-pickups = Recogidas
print-pickers = Recolectores
print-rows-served = Filas atendidas
print-sequence-hint = Las recogidas de un acarreador en orden: hora, recolector (×cajas cuando son varias seguidas), r = fila.
print-where-else = Las recogidas de cada acarreador en orden, caja a caja, están en la página del capataz en el teléfono (Harvest planner, «Mi cuadrilla», { $date }); esta hoja da la parte de cada acarreador.

yesterday = Ayer
yesterday-heading = Ayer: cuadrilla de { $leader }
yesterday-manager = El día después de cada cuadrilla está en la página «Ayer» del encargado.
yesterday-picked = { $date }: { $picked } kg recogidos.
yesterday-picked-of = { $date }: { $picked } kg recogidos de { $planned } kg previstos.
yesterday-last-tray = Última caja a las { $time }.
yesterday-nobody = Ese día nadie escaneó una caja para su cuadrilla.
yesterday-per-person = Por persona
yesterday-caption = Por persona (* horas estimadas a partir de los escaneos)
yesterday-name = Nombre
yesterday-hours = Horas
yesterday-no-trays = Todavía no se ha escaneado ninguna caja.
yesterday-back = El plan de su cuadrilla

job-not-started = sin empezar
job-waiting = esperando su turno
job-starting = empezando
job-steps = { $done } de { $total } { $unit ->
    [steps] pasos
    [team-day] pasadas de día de cuadrilla
   *[runs] pasadas
}
job-left = { $steps }, quedan { $left }
job-finished = terminado
job-failed = falló: { $why }
jobs-finished = { $ended } de { $count } terminados
jobs-now = ahora { $running }
jobs-waiting = { $count } en espera
left-seconds = unos { $count } s
left-minutes = unos { $count } min
left-hours = unas { $hours } h { $minutes } min
job-refresh = Actualizar
job-announce-finished = terminado; el resultado está en la página.
job-announce-stopped = detenido; la página dice por qué.

## The error page (its reason and message are English for now).
error-back = Volver a la página de inicio
error-log-in-again = Entrar como otra persona
