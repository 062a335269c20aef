## Harvest planner: नेपाली.
## Digits stay Latin (0–9), as on the packhouse tickets and scanners (src/i18n/mod.rs).

language-name = नेपाली
decimal-separator = .

date = { $year } { $month } { $day }, { $weekday }
weekday-1 = सोमबार
weekday-2 = मंगलबार
weekday-3 = बुधबार
weekday-4 = बिहिबार
weekday-5 = शुक्रबार
weekday-6 = शनिबार
weekday-7 = आइतबार
month-1 = जनवरी
month-2 = फेब्रुअरी
month-3 = मार्च
month-4 = अप्रिल
month-5 = मे
month-6 = जुन
month-7 = जुलाई
month-8 = अगस्ट
month-9 = सेप्टेम्बर
month-10 = अक्टोबर
month-11 = नोभेम्बर
month-12 = डिसेम्बर

count-workers = { $count ->
    [one] { $count } कामदार
   *[other] { $count } कामदारहरू
}
count-runners = { $count ->
    [one] { $count } ढुवानी गर्ने
   *[other] { $count } ढुवानी गर्नेहरू
}
count-robots = { $count ->
    [one] { $count } रोबोट
   *[other] { $count } रोबोटहरू
}
duration-seconds = { $count ->
    [one] { $count } सेकेन्ड
   *[other] { $count } सेकेन्ड
}
duration-minutes = { $count ->
    [one] { $count } मिनेट
   *[other] { $count } मिनेट
}
unit-kg = केजी

nav-main = मुख्य मेनु
nav-overview = सारांश
nav-imports = डेटा आयात
nav-plan = योजना
nav-workers = कामदारहरू
nav-review = सिजनको समीक्षा
nav-robots = रोबोटहरू
nav-pay = तलब
nav-settings = सेटिङ
nav-people = प्रयोगकर्ताहरू
nav-my-team = मेरो टोली
log-out = बाहिर निस्कनुहोस्

language = भाषा
language-change = बदल्नुहोस्

log-in = लग इन
login-name = लग इन नाम
login-password = पासवर्ड
login-none = लग इन छैन? म्यानेजरले “प्रयोगकर्ताहरू” पृष्ठमा (वा harvest user add ले) बनाइदिनुहुन्छ।
login-enter-login = आफ्नो लग इन नाम लेख्नुहोस्।
login-invalid = लग इन नाममा अक्षर, अङ्क र . _ @ - मात्र हुन्छ (बढीमा 64)।
login-enter-password = आफ्नो पासवर्ड लेख्नुहोस्।
login-wrong = लग इन नाम वा पासवर्ड गलत छ।
login-too-many-here = यो ठेगानाबाट धेरै पटक लग इन भयो; { $wait } पछि फेरि प्रयास गर्नुहोस्।
login-locked = यो लग इनका लागि धेरै असफल प्रयास भए; { $wait } पछि फेरि प्रयास गर्नुहोस्।
busy = सर्भर व्यस्त छ; केही बेरमा फेरि प्रयास गर्नुहोस्।

password-change = मेरो पासवर्ड बदल्नुहोस्
password-current = हालको पासवर्ड
password-new = नयाँ पासवर्ड
password-repeat = नयाँ पासवर्ड फेरि
password-length = कम्तीमा { $count } अक्षर।
password-too-short = पासवर्डमा कम्तीमा { $count } अक्षर हुन्छ।
password-differ = दुई नयाँ पासवर्ड मिलेनन्; फेरि लेख्नुहोस्।
password-wrong = यो तपाईंको हालको पासवर्ड होइन।
password-locked = हालको पासवर्ड धेरै पटक गलत भयो; { $wait } पछि फेरि प्रयास गर्नुहोस्।
password-changed = तपाईंको पासवर्ड बदलियो।
password-sessions-ended = अरू सबै ठाउँबाट तपाईं बाहिर निस्कनुभयो (अरू { $count } सत्र)।
password-logs-out = पासवर्ड बदल्दा अरू सबै फोन वा कम्प्युटरबाट तपाईं बाहिर निस्कनुहुन्छ।

team-of = टोली: { $leader }
team-pages = टोलीका पृष्ठहरू
team-none-published = अहिलेसम्म कुनै योजना प्रकाशित भएको छैन।
team-chooser = टोली नेताहरूले यहाँ आफ्नो टोलीको प्रकाशित योजना हेर्छन्। एउटा टोली खोल्नुहोस्:
team-not-linked = तपाईंको लग इन अझै कुनै टोली नेतासँग जोडिएको छैन; म्यानेजरलाई सोध्नुहोस्।
team-none-for-date = { $date } का लागि तपाईंको टोलीको योजना प्रकाशित भएको छैन।
team-none-yet = तपाईंको टोलीको योजना अझै प्रकाशित भएको छैन। पछि फेरि हेर्नुहोस्।
team-saved-copy = { $time } मा सुरक्षित गरिएको — पुरानो हुन सक्छ
team-yesterday-link = हिजो: तपाईंको टोलीले के टिप्यो
team-split-failed = ढुवानी गर्नेहरूको बाँडफाँट गणना हुन सकेन: { $why }
team-preparing = तपाईंको टोलीको खेत योजना तयार हुँदैछ
team-working-transport = तपाईंको टोलीको ट्रे ढुवानी गणना हुँदैछ

glance-heading = आजको दिन छोटकरीमा
glance-fields = खेत
glance-start = सुरु
glance-finish = सकिने अनुमान
glance-everyone-picks = सबै टिप्छन्, कोही ढुवानी गर्दैन।
glance-no-runners = ढुवानी गर्ने छैन: हरेक टिप्नेले आफ्नै ट्रे बोक्छ।
glance-runs-trays = ट्रे बोक्नेहरू:
glance-not-ready = खेत योजना (सकिने समय र को बोक्छ) अझै तयार छैन।

transport-label = ट्रे ढुवानी:
transport-by-manager = (म्यानेजरले छानेको)।
transport-by-comparison = (ढुवानी तुलनाले सिफारिस गरेको)।
transport-stale-note = यो टोली बदलिनुअघि गणना गरिएको हो।
transport-not-compared = (ढुवानी गर्नेहरूको बाँडफाँट; ढुवानी तुलना गरिएको छैन)।
transport-pending = ढुवानी गर्नेहरूको बाँडफाँट अनुसार
transport-when-ready = , खेत योजना तयार भएपछि।
transport-self = आफैँ बोक्ने
carrying-robots = { $count ->
    [one] { $count } रोबोटले ट्रे बोक्छ
   *[other] { $count } रोबोटहरूले ट्रे बोक्छन्
}
carrying-self = हरेक टिप्नेले आफ्नै ट्रे बोक्छ

plan-field-plan = खेत योजना
plan-fields = खेतहरू:
plan-status = { $status ->
    [draft] मस्यौदा
    [superseded] बदलिएको
   *[published] प्रकाशित
}
plan-expected-finish = सकिने अनुमान:
plan-all-picking = ({ $start } बाट टिप्ने; खेत { $field }; सबै टिप्छन्: { $carrying })।
plan-all-pick-note = तलका पङ्क्तिहरू बाँडफाँटका { $pickers } टिप्नेहरूको योजना हुन्, ढुवानी गर्नेहरूको भाग बिना (खेत सिमुलेटरले ढुवानी गर्नेहरूसहित मात्र दिनको योजना बनाउँछ, त्यसैले सबै टिप्ने योजना छैन)। यसलाई पङ्क्तिको क्रमका रूपमा लिनुहोस्: यसको समयले ढुवानी गर्नेहरू मान्छ; सबै टिप्दा माथिको सकिने समय अपेक्षा गर्नुहोस् (ढुवानी तुलनाको अनुमान)।
plan-unplanned-note = “पङ्क्ति तोकिएको छैन” भनिएकाहरूले पनि टिप्छन्: उनीहरूलाई अर्को खाली पङ्क्ति दिनुहोस्।
plan-with-split = ({ $start } बाट टिप्ने; खेत { $field }; { $runners ->
    [one] { $runners } ढुवानी गर्ने
   *[other] { $runners } ढुवानी गर्नेहरू
}, { $pickers ->
    [one] { $pickers } टिप्ने
   *[other] { $pickers } टिप्नेहरू
})।
plan-stale = यो बाँडफाँट गणना गरेपछि टोली बदलियो; यो पुरानो भयो।
plan-pickers-heading = टिप्नेहरू: कहाँबाट सुरु गर्ने, त्यसपछि हरेक सराइ
plan-pickers-hint = समय घडीको हो, टिप्ने काम { $start } मा सुरु हुन्छ; पङ्क्ति 1 बाट गनिन्छ; “पङ्क्ति 3–4” भनेको तिनका बीचको बाटो हो।
plan-rows = पङ्क्ति { $rows }
plan-start-in = सुरु: { $rows }
plan-done = सकियो
plan-unplanned = पङ्क्ति तोकिएको छैन: अर्को खाली पङ्क्तिमा सुरु गर्नुहोस्
plan-runners-heading = ढुवानी गर्नेहरू: क्रमअनुसार ट्रे उठाउने
plan-as-filled = टिप्नेहरूले भर्दै जाँदा ट्रे उठाउँछ
plan-pickup = { $picker }, ट्रे { $tray } · पङ्क्ति { $row }
plan-who = टोलीमा को को छन्
plan-role = { $role ->
    [runner] ढुवानी गर्ने
   *[picker] टिप्ने
}

print-hint = समय घडीको हो, टिप्ने काम { $start } मा सुरु हुन्छ; पङ्क्ति 1 बाट गनिन्छ। हरेक टिप्ने दिइएको समयमा अर्को पङ्क्तिमा सर्छ।
print-picker = टिप्ने
print-rows-from = क्रमअनुसार पङ्क्ति, देखि (घण्टा:मिनेट)
print-nobody-runs = कोही ढुवानी गर्दैन: { $carrying }। पङ्क्तिहरू बाँडफाँटका टिप्नेहरूका हुन् (खेत सिमुलेटरले ढुवानी गर्नेहरूसहित मात्र योजना बनाउँछ); सकिने समय ढुवानी तुलनाको हो।
print-runner = ढुवानी गर्ने
print-trays = ट्रे
print-pickups = उठाइ
print-pickers = टिप्नेहरू
print-rows-served = सेवा दिइने पङ्क्ति
print-sequence-hint = ढुवानी गर्नेको क्रमअनुसार उठाइ: समय, टिप्ने (लगातार धेरै भए ×ट्रे), r = पङ्क्ति।
print-where-else = हरेक ढुवानी गर्नेको ट्रे-ट्रे गरी क्रमअनुसार उठाइ टोली नेताको फोन पृष्ठमा छ (Harvest planner, “मेरो टोली”, { $date }); यो पानाले हरेकको भाग देखाउँछ।

yesterday = हिजो
yesterday-heading = हिजो: { $leader } को टोली
yesterday-manager = हरेक टोलीको भोलिपल्टको विवरण म्यानेजरको “हिजो” पृष्ठमा छ।
yesterday-picked = { $date }: { $picked } केजी टिपियो।
yesterday-picked-of = { $date }: योजनाको { $planned } केजीमध्ये { $picked } केजी टिपियो।
yesterday-last-tray = अन्तिम ट्रे { $time } मा।
yesterday-nobody = त्यस दिन तपाईंको टोलीका लागि कसैले ट्रे स्क्यान गरेन।
yesterday-per-person = प्रति व्यक्ति
yesterday-caption = प्रति व्यक्ति (* घण्टा स्क्यानबाट अनुमान गरिएको)
yesterday-name = नाम
yesterday-hours = घण्टा
yesterday-no-trays = अहिलेसम्म कुनै ट्रे स्क्यान भएको छैन।
yesterday-back = तपाईंको टोलीको योजना

job-not-started = सुरु भएको छैन
job-waiting = आफ्नो पालो पर्खिँदै
job-starting = सुरु हुँदैछ
job-steps = { $total } मध्ये { $done } { $unit ->
    [steps] चरण
    [team-day] टोली-दिन दौड
   *[runs] दौड
}
job-left = { $steps }, { $left } बाँकी
job-finished = सकियो
job-failed = असफल: { $why }
jobs-finished = { $count } मध्ये { $ended } सकिए
jobs-now = अहिले { $running }
jobs-waiting = { $count } पर्खिँदै
left-seconds = करिब { $count } सेकेन्ड
left-minutes = करिब { $count } मिनेट
left-hours = करिब { $hours } घण्टा { $minutes } मिनेट
job-refresh = फेरि लोड गर्नुहोस्
job-announce-finished = सकियो; नतिजा पृष्ठमा छ।
job-announce-stopped = रोकियो; कारण पृष्ठमा छ।

## The error page (its reason and message are English for now).
error-back = सुरु पृष्ठमा फर्कनुहोस्
error-log-in-again = अर्को व्यक्तिको रूपमा लग इन गर्नुहोस्
