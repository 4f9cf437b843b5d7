<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
<context>
    <name>ClusterWorkspace</name>
    <message>
        <source>Layout search</source>
        <translation>Поиск компоновки</translation>
    </message>
    <message>
        <source>Search layouts</source>
        <translation>Искать компоновки</translation>
    </message>
    <message>
        <source>Branch and bound over the permutations of layout_search.movable_modules (the core&apos;s search-layout command)</source>
        <translation>Метод ветвей и границ по перестановкам layout_search.movable_modules (команда ядра search-layout)</translation>
    </message>
    <message>
        <source>Not searched yet.</source>
        <translation>Поиск ещё не выполнялся.</translation>
    </message>
    <message>
        <source>Add the best layout to the study</source>
        <translation>Добавить лучшую компоновку в исследование</translation>
    </message>
    <message>
        <source>Layout search finished</source>
        <translation>Поиск компоновки завершён</translation>
    </message>
    <message>
        <source>The layout search failed: %1</source>
        <translation>Поиск компоновки завершился ошибкой: %1</translation>
    </message>
    <message>
        <source>The layout search was cancelled.</source>
        <translation>Поиск компоновки отменён.</translation>
    </message>
    <message>
        <source>Layout (module positions)</source>
        <translation>Компоновка (расположение модулей)</translation>
    </message>
    <message>
        <source>The layout shown in the tool picture; drag a module there onto another port to move or swap it</source>
        <translation>Компоновка, показанная на схеме установки; перетащите там модуль на другой порт, чтобы переместить его или поменять местами</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Дублировать</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>Clusters and robots</source>
        <translation>Кластеры и роботы</translation>
    </message>
    <message>
        <source>cluster</source>
        <translation>кластер</translation>
    </message>
    <message>
        <source>ports</source>
        <translation>порты</translation>
    </message>
    <message>
        <source>arms</source>
        <translation>руки</translation>
    </message>
    <message>
        <source>ω, rad/s</source>
        <translation>ω, рад/с</translation>
    </message>
    <message>
        <source>pick, s</source>
        <translation>захв., с</translation>
    </message>
    <message>
        <source>place, s</source>
        <translation>уклад., с</translation>
    </message>
    <message>
        <source>rests at</source>
        <translation>покой</translation>
    </message>
    <message>
        <source>Ports are equally spaced; a move takes rotation angle / ω + pick + place</source>
        <translation>Порты расположены равномерно; перенос длится угол поворота / ω + захват + укладка</translation>
    </message>
    <message>
        <source>Lot (wafers per type)</source>
        <translation>Партия (пластин каждого типа)</translation>
    </message>
    <message>
        <source>Recipes (route and operation durations)</source>
        <translation>Рецепты (маршрут и длительности операций)</translation>
    </message>
    <message>
        <source>type</source>
        <translation>тип</translation>
    </message>
    <message>
        <source>step</source>
        <translation>шаг</translation>
    </message>
    <message>
        <source>module</source>
        <translation>модуль</translation>
    </message>
    <message>
        <source>duration, s</source>
        <translation>время, с</translation>
    </message>
    <message>
        <source>Add operation</source>
        <translation>Добавить операцию</translation>
    </message>
    <message>
        <source>Append an operation to the route of the selected row&apos;s wafer type</source>
        <translation>Добавить операцию в конец маршрута типа пластин выбранной строки</translation>
    </message>
    <message>
        <source>Remove operation</source>
        <translation>Удалить операцию</translation>
    </message>
    <message>
        <source>Add wafer type</source>
        <translation>Добавить тип пластин</translation>
    </message>
    <message>
        <source>A new wafer type with the route of the selected row&apos;s type</source>
        <translation>Новый тип пластин с маршрутом типа выбранной строки</translation>
    </message>
    <message>
        <source>Remove wafer type</source>
        <translation>Удалить тип пластин</translation>
    </message>
    <message>
        <source>Run: all launch orders of every layout  (F5)</source>
        <translation>Запуск: все порядки запуска всех компоновок  (F5)</translation>
    </message>
    <message>
        <source>waiting (blocked in a module, held on an arm)</source>
        <translation>ожидание (блокировка в модуле, удержание на руке)</translation>
    </message>
    <message>
        <source>Gantt charts of layout</source>
        <translation>Диаграммы Ганта компоновки</translation>
    </message>
    <message>
        <source>wheel: zoom · drag: pan · double-click: all</source>
        <translation>колесо: масштаб · перетаскивание: сдвиг · двойной щелчок: всё</translation>
    </message>
    <message>
        <source>Export image…</source>
        <translation>Экспорт изображения…</translation>
    </message>
    <message>
        <source>Export events CSV…</source>
        <translation>Экспорт событий в CSV…</translation>
    </message>
    <message>
        <source>Press Run (F5) to search the launch orders of every layout.</source>
        <translation>Нажмите «Запуск» (F5), чтобы перебрать порядки запуска всех компоновок.</translation>
    </message>
    <message>
        <source>The Gantt charts of the best and the worst launch order appear here after a run.</source>
        <translation>После расчёта здесь появятся диаграммы Ганта для лучшего и худшего порядков запуска.</translation>
    </message>
    <message>
        <source>New cluster tool</source>
        <translation>Новая кластерная установка</translation>
    </message>
    <message>
        <source>Move module %1 to port %2</source>
        <translation>перемещение модуля %1 на порт %2</translation>
    </message>
    <message>
        <source>Swap modules %1 and %2</source>
        <translation>обмен модулей %1 и %2</translation>
    </message>
    <message>
        <source>%1 wafers of type %2</source>
        <translation>пластин типа %2: %1</translation>
    </message>
    <message>
        <source>Type %1 step %2: module %3, %4 s</source>
        <translation>тип %1, шаг %2: модуль %3, %4 с</translation>
    </message>
    <message>
        <source>Add an operation to type %1</source>
        <translation>добавление операции в тип %1</translation>
    </message>
    <message>
        <source>Remove step %1 of type %2</source>
        <translation>удаление шага %1 типа %2</translation>
    </message>
    <message>
        <source>Add wafer type %1</source>
        <translation>добавление типа пластин %1</translation>
    </message>
    <message>
        <source>Remove wafer type %1</source>
        <translation>удаление типа пластин %1</translation>
    </message>
    <message>
        <source>%1 (copy)</source>
        <translation>%1 (копия)</translation>
    </message>
    <message>
        <source>Duplicate layout %1</source>
        <translation>дублирование компоновки %1</translation>
    </message>
    <message>
        <source>Remove layout %1</source>
        <translation>удаление компоновки %1</translation>
    </message>
    <message>
        <source>best of the layout search (%1 s)</source>
        <translation>лучшая по поиску компоновки (%1 с)</translation>
    </message>
    <message>
        <source>Add layout %1</source>
        <translation>добавление компоновки %1</translation>
    </message>
    <message>
        <source>Not applied: the duration of type %1 step %2 must be a number of seconds, not “%3”.</source>
        <translation>Не применено: длительность шага %2 типа %1 должна быть числом секунд, а не «%3».</translation>
    </message>
    <message>
        <source>Not applied: %1 of cluster %2 must be %3, not “%4”.</source>
        <translation>Не применено: поле «%1» кластера %2 должно быть %3, а не «%4».</translation>
    </message>
    <message>
        <source>a whole number</source>
        <translation>целым числом</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>числом</translation>
    </message>
    <message>
        <source>Cluster %1: %2 = %3</source>
        <translation>кластер %1: %2 = %3</translation>
    </message>
    <message>
        <source>The tool cannot be drawn:
%1</source>
        <translation>Установку невозможно нарисовать:
%1</translation>
    </message>
    <message>
        <source>The study has changed since the last run: press Run (F5) to update the results.</source>
        <translation>Исследование изменилось после последнего расчёта: нажмите «Запуск» (F5), чтобы обновить результаты.</translation>
    </message>
    <message>
        <source>ω = %1 rad/s = %2π rad/s</source>
        <translation>ω = %1 рад/с = %2π рад/с</translation>
    </message>
    <message>
        <source> wafers</source>
        <translation> пласт.</translation>
    </message>
    <message>
        <source>Type %1</source>
        <translation>Тип %1</translation>
    </message>
    <message>
        <source>%1 — min %2 s, max %3 s</source>
        <translation>%1 — мин. %2 с, макс. %3 с</translation>
    </message>
    <message>
        <source>type %1</source>
        <translation>тип %1</translation>
    </message>
    <message>
        <source>lot time %1 s</source>
        <translation>время партии %1 с</translation>
    </message>
    <message>
        <source>wafer %1 (type %2): %3</source>
        <translation>пластина %1 (тип %2): %3</translation>
    </message>
    <message>
        <source> at port %1</source>
        <translation> у порта %1</translation>
    </message>
    <message>
        <source>Layout %1, best launch order (%2): lot time %3 s</source>
        <translation>Компоновка %1, лучший порядок запуска (%2): время партии %3 с</translation>
    </message>
    <message>
        <source>Layout %1, worst launch order (%2): lot time %3 s</source>
        <translation>Компоновка %1, худший порядок запуска (%2): время партии %3 с</translation>
    </message>
    <message>
        <source>The Gantt chart cannot be shown: %1</source>
        <translation>Диаграмму Ганта невозможно показать: %1</translation>
    </message>
    <message>
        <source>Cannot search: %1</source>
        <translation>Поиск невозможен: %1</translation>
    </message>
    <message>
        <source>Searching…</source>
        <translation>Поиск…</translation>
    </message>
    <message>
        <source>Searching layouts…</source>
        <translation>Поиск компоновок…</translation>
    </message>
    <message>
        <source>None of the %1 layouts can finish the lot.</source>
        <translation>Ни одна из компоновок (%1) не может завершить партию.</translation>
    </message>
    <message>
        <source>Best layout: %1
lot time %2 s with order %3; its lower bound %4 s (gap %5 %)
%6 layouts: %7 evaluated, %8 pruned by the bound, %9 deadlocked</source>
        <translation>Лучшая компоновка: %1
время партии %2 с при порядке %3; нижняя граница %4 с (разрыв %5 %)
компоновок: %6; рассчитано %7, отсечено по границе %8, с взаимной блокировкой %9</translation>
    </message>
    <message>
        <source>Run the study first: the report shows the results of the last run.</source>
        <translation>Сначала запустите исследование: в отчёте приводятся результаты последнего расчёта.</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Результаты</translation>
    </message>
    <message>
        <source>Routes of the wafer types per layout (module(ring))</source>
        <translation>Маршруты типов пластин по компоновкам (модуль(кольцо))</translation>
    </message>
    <message>
        <source>Gantt charts of layout %1: the best launch order above, the worst below. Rows: modules, link buffers, robot arms with their utilisation; bars: wafers by type (thin: waiting); highlighted: the bottleneck row.</source>
        <translation>Диаграммы Ганта компоновки %1: сверху лучший порядок запуска, снизу худший. Строки: модули, буферы связи, руки роботов с их загрузкой; полосы: пластины по типам (тонкие — ожидание); выделена строка узкого места.</translation>
    </message>
    <message>
        <source>Cluster</source>
        <translation>Кластер</translation>
    </message>
</context>
<context>
    <name>ColourPerceptionPanel</name>
    <message>
        <source>Run the study to see the test colours under each lamp.</source>
        <translation>Запустите исследование, чтобы увидеть образцы цвета под каждой лампой.</translation>
    </message>
    <message>
        <source>The test colour table has unexpected columns; see its tab in the results.</source>
        <translation>В таблице образцов цвета неожиданные столбцы; см. её вкладку в результатах.</translation>
    </message>
    <message>
        <source>The run rendered no test colours.</source>
        <translation>Расчёт не дал ни одного образца цвета.</translation>
    </message>
    <message>
        <source>reference | lamp</source>
        <translation>эталон | лампа</translation>
    </message>
    <message>
        <source>Left half: under the lamp&apos;s reference illuminant · right half: under the lamp · number: CIEDE2000 ΔE00 · ◤ colour clipped to the sRGB gamut (shown inexactly)</source>
        <translation>Левая половина — под эталонным источником для лампы · правая половина — под лампой · число — CIEDE2000 ΔE00 · ◤ цвет обрезан до охвата sRGB (показан неточно)</translation>
    </message>
    <message>
        <source>ΔE %1</source>
        <translation>ΔE %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; under &lt;b&gt;%2&lt;/b&gt;&lt;br&gt;reference %3 · lamp %4&lt;br&gt;ΔE00 = %5</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; под &lt;b&gt;%2&lt;/b&gt;&lt;br&gt;эталон %3 · лампа %4&lt;br&gt;ΔE00 = %5</translation>
    </message>
    <message>
        <source>&lt;br&gt;out of the sRGB gamut: %1</source>
        <translation>&lt;br&gt;вне охвата sRGB: %1</translation>
    </message>
</context>
<context>
    <name>ColumnPid</name>
    <message>
        <source>Stage 1: MEA overhead, DEA + TEA to stage 2</source>
        <translation>Ступень 1: МЭА верхом, ДЭА + ТЭА на ступень 2</translation>
    </message>
    <message>
        <source>Stage 2: DEA overhead, TEA bottoms</source>
        <translation>Ступень 2: ДЭА верхом, ТЭА кубом</translation>
    </message>
    <message>
        <source>to vacuum</source>
        <translation>на вакуум</translation>
    </message>
    <message>
        <source>MEA</source>
        <translation>МЭА</translation>
    </message>
    <message>
        <source>DEA</source>
        <translation>ДЭА</translation>
    </message>
    <message>
        <source>feed</source>
        <translation>питание</translation>
    </message>
    <message>
        <source>steam</source>
        <translation>пар</translation>
    </message>
    <message>
        <source>TEA</source>
        <translation>ТЭА</translation>
    </message>
</context>
<context>
    <name>ColumnWorkspace</name>
    <message>
        <source>Flows</source>
        <translation>Расходы</translation>
    </message>
    <message>
        <source>Distillate Xd</source>
        <translation>Верх Xd</translation>
    </message>
    <message>
        <source>Bottoms Xw</source>
        <translation>Куб Xw</translation>
    </message>
    <message>
        <source>Steam pressure</source>
        <translation>Давл. пара</translation>
    </message>
    <message>
        <source>Levels</source>
        <translation>Уровни</translation>
    </message>
    <message>
        <source>Trends, stage %1</source>
        <translation>Тренды, ступень %1</translation>
    </message>
    <message>
        <source>Tag</source>
        <translation>Позиция</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Описание</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Граница</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Значение</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>Предел</translation>
    </message>
    <message>
        <source>Since</source>
        <translation>С момента</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Состояние</translation>
    </message>
    <message>
        <source>Acknowledge</source>
        <translation>Квитировать</translation>
    </message>
    <message>
        <source>Acknowledge all</source>
        <translation>Квитировать все</translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation>Сигнализация</translation>
    </message>
    <message>
        <source>Journals</source>
        <translation>Журналы</translation>
    </message>
    <message>
        <source>Product</source>
        <translation>Продукт</translation>
    </message>
    <message>
        <source>Produced, t</source>
        <translation>Выработано, т</translation>
    </message>
    <message>
        <source>Mean purity</source>
        <translation>Ср. чистота</translation>
    </message>
    <message>
        <source>Purity now</source>
        <translation>Тек. чистота</translation>
    </message>
    <message>
        <source>Steam, t</source>
        <translation>Пар, т</translation>
    </message>
    <message>
        <source>Steam per tonne</source>
        <translation>Пар на тонну</translation>
    </message>
    <message>
        <source>Out of spec, h</source>
        <translation>Вне норм, ч</translation>
    </message>
    <message>
        <source>Accounting</source>
        <translation>Учёт</translation>
    </message>
    <message>
        <source>Scheme comparison</source>
        <translation>Сравнение схем</translation>
    </message>
    <message>
        <source>Archive: %1</source>
        <translation>Архив: %1</translation>
    </message>
    <message>
        <source>The comparison failed: %1</source>
        <translation>Сравнение завершилось ошибкой: %1</translation>
    </message>
    <message>
        <source>New column study</source>
        <translation>Новое исследование колонны</translation>
    </message>
    <message>
        <source>Study valid.</source>
        <translation>Исследование корректно.</translation>
    </message>
    <message>
        <source>Set %1</source>
        <translation>изменение: %1</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Длительность</translation>
    </message>
    <message>
        <source>s</source>
        <translation>с</translation>
    </message>
    <message>
        <source>Feed flow</source>
        <translation>Расход питания</translation>
    </message>
    <message>
        <source>kmol/h</source>
        <translation>кмоль/ч</translation>
    </message>
    <message>
        <source>Feed MEA</source>
        <translation>МЭА в питании</translation>
    </message>
    <message>
        <source>mol/mol</source>
        <translation>моль/моль</translation>
    </message>
    <message>
        <source>Feed DEA</source>
        <translation>ДЭА в питании</translation>
    </message>
    <message>
        <source>Stage %1 targets</source>
        <translation>Задания ступени %1</translation>
    </message>
    <message>
        <source>Xd target (stage %1)</source>
        <translation>Задание Xd (ступень %1)</translation>
    </message>
    <message>
        <source>Xw target (stage %1)</source>
        <translation>Задание Xw (ступень %1)</translation>
    </message>
    <message>
        <source>Reflux ratio α (stage %1)</source>
        <translation>Флегмовое число α (ступень %1)</translation>
    </message>
    <message>
        <source>Disturbances of the stage 1 feed</source>
        <translation>Возмущения питания ступени 1</translation>
    </message>
    <message>
        <source>Signal</source>
        <translation>Сигнал</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Вид</translation>
    </message>
    <message>
        <source>Start, s</source>
        <translation>Начало, с</translation>
    </message>
    <message>
        <source>End, s</source>
        <translation>Конец, с</translation>
    </message>
    <message>
        <source>Amplitude</source>
        <translation>Амплитуда</translation>
    </message>
    <message>
        <source>Period, s</source>
        <translation>Период, с</translation>
    </message>
    <message>
        <source>Signal: F, x_MEA or x_DEA; kind: step, ramp, sine, noise (scripted tables are kept as they are)</source>
        <translation>Сигнал: F, x_MEA или x_DEA; вид: step, ramp, sine, noise (табличные сценарии сохраняются как есть)</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Добавить</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Сценарий</translation>
    </message>
    <message>
        <source>Edit disturbance</source>
        <translation>изменение возмущения</translation>
    </message>
    <message>
        <source>Add disturbance</source>
        <translation>добавление возмущения</translation>
    </message>
    <message>
        <source>Remove disturbance</source>
        <translation>удаление возмущения</translation>
    </message>
    <message>
        <source>Regulation band per tag (empty = open side); outside it is a violation and an alarm.</source>
        <translation>Границы регламента по позициям (пусто — без границы); выход за них — нарушение регламента и сигнализация.</translation>
    </message>
    <message>
        <source>Low</source>
        <translation>Нижняя</translation>
    </message>
    <message>
        <source>High</source>
        <translation>Верхняя</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>Границы</translation>
    </message>
    <message>
        <source>Edit limit</source>
        <translation>изменение границы</translation>
    </message>
    <message>
        <source>Remove limit</source>
        <translation>удаление границы</translation>
    </message>
    <message>
        <source>P4 rule base (fuzzylite syntax, one rule per line). Inputs Xd, Xw: low, ok, high; output dD: decrease_much, decrease, hold, increase, increase_much.</source>
        <translation>База правил P4 (синтаксис fuzzylite, по правилу на строку). Входы Xd, Xw: low, ok, high; выход dD: decrease_much, decrease, hold, increase, increase_much.</translation>
    </message>
    <message>
        <source>Apply rules</source>
        <translation>Применить правила</translation>
    </message>
    <message>
        <source>Edit fuzzy rules</source>
        <translation>изменение нечётких правил</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Коэффициент</translation>
    </message>
    <message>
        <source>kmol/h per min</source>
        <translation>кмоль/ч в мин</translation>
    </message>
    <message>
        <source>Xd scale</source>
        <translation>Масштаб Xd</translation>
    </message>
    <message>
        <source>Xw scale</source>
        <translation>Масштаб Xw</translation>
    </message>
    <message>
        <source>ΔD bound</source>
        <translation>Предел ΔD</translation>
    </message>
    <message>
        <source>Fuzzy P4</source>
        <translation>Нечёткий P4</translation>
    </message>
    <message>
        <source>Loop tuning at the start of a run (live changes: the faceplate).</source>
        <translation>Настройка контуров на начало прогона (изменения на ходу — в панели контура).</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>Контур</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>Ti, s</source>
        <translation>Ti, с</translation>
    </message>
    <message>
        <source>Td, s</source>
        <translation>Td, с</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Режим</translation>
    </message>
    <message>
        <source>Tuning</source>
        <translation>Настройка</translation>
    </message>
    <message>
        <source>Edit loop tuning</source>
        <translation>изменение настройки контуров</translation>
    </message>
    <message>
        <source>Rename study</source>
        <translation>переименование исследования</translation>
    </message>
    <message>
        <source>Edit description</source>
        <translation>изменение описания</translation>
    </message>
    <message numerus="yes">
        <source>%n points</source>
        <translation>
            <numerusform>%n точка</numerusform>
            <numerusform>%n точки</numerusform>
            <numerusform>%n точек</numerusform>
        </translation>
    </message>
    <message>
        <source>Live run</source>
        <translation>Моделирование</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Старт</translation>
    </message>
    <message>
        <source>Start the live simulation of the study (again from its design state)</source>
        <translation>Запустить моделирование исследования в реальном времени (заново, из проектного режима)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Пауза</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Шаг</translation>
    </message>
    <message>
        <source>Advance one archive period while paused</source>
        <translation>На паузе: продвинуться на один период архива</translation>
    </message>
    <message>
        <source>next to the study, or the application data folder</source>
        <translation>у исследования или в папке данных</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <source>Simulated time between archived samples (the trends&apos; resolution)</source>
        <translation>Модельное время между записями архива (разрешение трендов)</translation>
    </message>
    <message>
        <source>Not running.</source>
        <translation>Не запущено.</translation>
    </message>
    <message>
        <source>Compare schemes (batch run)</source>
        <translation>Сравнить схемы (пакетный прогон)</translation>
    </message>
    <message>
        <source>Run the scenario with the combined scheme and with plain feedback; results in the Scheme comparison tab</source>
        <translation>Прогнать сценарий с комбинированной схемой и с обычной обратной связью; результаты — на вкладке «Сравнение схем»</translation>
    </message>
    <message>
        <source>Scheme</source>
        <translation>Схема</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Скорость</translation>
    </message>
    <message>
        <source>Archive every</source>
        <translation>Архив каждые</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>Архив</translation>
    </message>
    <message>
        <source>Archive database</source>
        <translation>База данных архива</translation>
    </message>
    <message>
        <source>SQLite archive (*.sqlite)</source>
        <translation>Архив SQLite (*.sqlite)</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Не удалось запустить: %1</translation>
    </message>
    <message>
        <source>Simulation stopped: %1</source>
        <translation>Моделирование остановлено: %1</translation>
    </message>
    <message>
        <source>Faceplate</source>
        <translation>Панель контура</translation>
    </message>
    <message>
        <source>Settling the design steady state…</source>
        <translation>Выход на проектный установившийся режим…</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Перезапуск</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Продолжить</translation>
    </message>
    <message>
        <source>Start the live run first.</source>
        <translation>Сначала запустите моделирование.</translation>
    </message>
    <message>
        <source>%1, stage %2</source>
        <translation>%1, ступень %2</translation>
    </message>
    <message>
        <source>Simulated %1 (archive %2), %3× real time%4</source>
        <translation>Модель %1 (архив %2), темп %3×%4</translation>
    </message>
    <message>
        <source>, paused</source>
        <translation>, пауза</translation>
    </message>
    <message>
        <source>high</source>
        <translation>верхняя</translation>
    </message>
    <message>
        <source>low</source>
        <translation>нижняя</translation>
    </message>
    <message>
        <source>acknowledged</source>
        <translation>квитировано</translation>
    </message>
    <message>
        <source>UNACKNOWLEDGED</source>
        <translation>НЕ КВИТИРОВАНО</translation>
    </message>
    <message>
        <source>Alarms (%1)</source>
        <translation>Сигнализация (%1)</translation>
    </message>
    <message>
        <source>operator</source>
        <translation>оператор</translation>
    </message>
    <message>
        <source>alarm acknowledged</source>
        <translation>сигнализация квитирована</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Обновить</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Экспорт в CSV…</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Файлы CSV (*.csv)</translation>
    </message>
    <message>
        <source>Regulation violations</source>
        <translation>Нарушения технологического регламента</translation>
    </message>
    <message>
        <source>End</source>
        <translation>Конец</translation>
    </message>
    <message>
        <source>Peak</source>
        <translation>Пик</translation>
    </message>
    <message>
        <source>Operator decisions</source>
        <translation>Журнал действий оператора</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Время</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Пользователь</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Действие</translation>
    </message>
    <message>
        <source>Old</source>
        <translation>Было</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Стало</translation>
    </message>
    <message>
        <source>Comment</source>
        <translation>Комментарий</translation>
    </message>
    <message>
        <source>active</source>
        <translation>активно</translation>
    </message>
    <message>
        <source>Feed %1 kmol, products %2 kmol, holdup change %3 kmol: balance closure %4</source>
        <translation>Питание %1 кмоль, продукты %2 кмоль, изменение задержки %3 кмоль: невязка баланса %4</translation>
    </message>
    <message>
        <source>Comparison finished.</source>
        <translation>Сравнение завершено.</translation>
    </message>
    <message>
        <source>Run the live simulation or the scheme comparison first: the report shows their results.</source>
        <translation>Сначала выполните моделирование или сравнение схем: отчёт показывает их результаты.</translation>
    </message>
    <message>
        <source>Column: %1</source>
        <translation>Колонна: %1</translation>
    </message>
    <message>
        <source>Process diagram at %1 (archive time)</source>
        <translation>Технологическая схема на %1 (время архива)</translation>
    </message>
    <message>
        <source>Production accounting</source>
        <translation>Учёт производства</translation>
    </message>
    <message>
        <source>Column</source>
        <translation>Колонна</translation>
    </message>
    <message>
        <source>Load a study: its P&amp;ID appears here.</source>
        <translation>Загрузите исследование: здесь появится его схема КИПиА.</translation>
    </message>
    <message>
        <source>Comparison figures</source>
        <translation>Графики сравнения</translation>
    </message>
    <message>
        <source>Design point of the study is being settled… Press Start (Live run) to simulate the plant.</source>
        <translation>Расчёт проектного режима… Нажмите «Старт» (Моделирование), чтобы запустить модель установки.</translation>
    </message>
    <message>
        <source>The design point could not be settled: %1</source>
        <translation>Проектный режим не установился: %1</translation>
    </message>
    <message>
        <source>Design point of the study (not running). Press Start (Live run) to simulate the plant.</source>
        <translation>Проектный режим исследования (модель не запущена). Нажмите «Старт» (Моделирование), чтобы запустить модель установки.</translation>
    </message>
    <message>
        <source>Live run, %1</source>
        <translation>Моделирование, %1</translation>
    </message>
</context>
<context>
    <name>DockWorkspace</name>
    <message>
        <source>uniform on ±limit</source>
        <translation>равномерное на ±пределе</translation>
    </message>
    <message>
        <source>normal, σ = limit/3</source>
        <translation>нормальное, σ = предел/3</translation>
    </message>
    <message>
        <source>How the error is spread within its passport limit (Monte Carlo and first-order σ)</source>
        <translation>Как ошибка распределена в пределах паспортного допуска (Монте-Карло и σ первого порядка)</translation>
    </message>
    <message>
        <source>Dock and pre-dock area (dock frame: x along, y across, z up)</source>
        <translation>Док и придоковая зона (оси: x вдоль, y поперёк, z вверх)</translation>
    </message>
    <message>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <source>length</source>
        <translation>длина</translation>
    </message>
    <message>
        <source>width</source>
        <translation>ширина</translation>
    </message>
    <message>
        <source>depth</source>
        <translation>глубина</translation>
    </message>
    <message>
        <source>pre-dock x from</source>
        <translation>зона: x от</translation>
    </message>
    <message>
        <source>to</source>
        <translation>до</translation>
    </message>
    <message>
        <source>y from</source>
        <translation>y от</translation>
    </message>
    <message>
        <source>ground z</source>
        <translation>z земли</translation>
    </message>
    <message>
        <source>The dock floor is at z = −depth; the pre-dock area is where stations may stand (and where the placement heat map is drawn)</source>
        <translation>Дно дока на z = −глубина; в придоковой зоне могут стоять станции (там же строится тепловая карта расстановки)</translation>
    </message>
    <message>
        <source>Ship pose: origin O1 = (a, b, c), turned ψ → ϑ → γ</source>
        <translation>Положение судна: O1 = (a, b, c), повороты ψ → ϑ → γ</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>yaw about z</source>
        <translation>рыскание вокруг z</translation>
    </message>
    <message>
        <source>pitch about y (within ±89°)</source>
        <translation>дифферент вокруг y (в пределах ±89°)</translation>
    </message>
    <message>
        <source>roll about x</source>
        <translation>крен вокруг x</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Добавить</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>Add %1</source>
        <translation>добавление строки (%1)</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>удаление строки (%1)</translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation>правка таблицы (%1)</translation>
    </message>
    <message>
        <source>Stations (theodolites)</source>
        <translation>Станции (теодолиты)</translation>
    </message>
    <message>
        <source>geodetic network (stations on known points)</source>
        <translation>геодезическая сеть (станции на известных пунктах)</translation>
    </message>
    <message>
        <source>isolated bases tied by common points</source>
        <translation>изолированные базы, связанные общими точками</translation>
    </message>
    <message>
        <source>Approach</source>
        <translation>Схема</translation>
    </message>
    <message>
        <source>Station positions in the dock frame, m; isolated approach: the base of each (base 0 is tied to the dock)</source>
        <translation>Положения станций в системе дока, м; для изолированных баз — база каждой (база 0 привязана к доку)</translation>
    </message>
    <message>
        <source>station</source>
        <translation>станция</translation>
    </message>
    <message>
        <source>Blocks (boxes in drawing coordinates, m)</source>
        <translation>Блоки (габариты по чертежу, м)</translation>
    </message>
    <message>
        <source>block</source>
        <translation>блок</translation>
    </message>
    <message>
        <source>Characteristic points (drawing coordinates x1, y1, z1, m)</source>
        <translation>Характерные точки (по чертежу x1, y1, z1, м)</translation>
    </message>
    <message>
        <source>block: the block the point belongs to (a new name adds a block); stations: who sights it, comma-separated (empty = every station of its base)</source>
        <translation>блок: блок, которому принадлежит точка (новое имя добавляет блок); станции: кто её визирует, через запятую (пусто — все станции её базы)</translation>
    </message>
    <message>
        <source>block 1</source>
        <translation>блок 1</translation>
    </message>
    <message>
        <source>point</source>
        <translation>точка</translation>
    </message>
    <message>
        <source>Common points (dock frame, m): marks both bases sight</source>
        <translation>Общие точки (док, м): марки, видимые с обеих баз</translation>
    </message>
    <message>
        <source>common point</source>
        <translation>общая точка</translation>
    </message>
    <message>
        <source>Instrument passport and other error limits</source>
        <translation>Паспорт прибора и прочие пределы ошибок</translation>
    </message>
    <message>
        <source> ″</source>
        <translation> ″</translation>
    </message>
    <message>
        <source>δT: the theodolite&apos;s angle error limit (azimuth and elevation), arc-seconds</source>
        <translation>δT: предельная ошибка угла теодолита (азимут и угол места), угловые секунды</translation>
    </message>
    <message>
        <source>angle δT</source>
        <translation>угол δT</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> мм</translation>
    </message>
    <message>
        <source>Station (network point) errors Δx0, Δy0, Δz0</source>
        <translation>Ошибки станций (пунктов сети) Δx0, Δy0, Δz0</translation>
    </message>
    <message>
        <source>Pose errors Δa, Δb, Δc and Δψ, Δϑ, Δγ</source>
        <translation>Ошибки положения Δa, Δb, Δc и Δψ, Δϑ, Δγ</translation>
    </message>
    <message>
        <source>Drawing coordinate errors Δx1, Δy1, Δz1</source>
        <translation>Ошибки координат чертежа Δx1, Δy1, Δz1</translation>
    </message>
    <message>
        <source>Measured angles</source>
        <translation>Измеренные углы</translation>
    </message>
    <message>
        <source>A, °</source>
        <translation>A, °</translation>
    </message>
    <message>
        <source>φ, °</source>
        <translation>φ, °</translation>
    </message>
    <message>
        <source>Import CSV…</source>
        <translation>Импорт CSV…</translation>
    </message>
    <message>
        <source>Columns point, station, A_deg, phi_deg separated by &apos;,&apos;, &apos;;&apos; or tab (decimal comma with &apos;;&apos; or tab); a header line and # comments are allowed</source>
        <translation>Столбцы point, station, A_deg, phi_deg через «,», «;» или табуляцию (десятичная запятая — при «;» или табуляции); допускаются строка заголовка и комментарии #</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Очистить</translation>
    </message>
    <message>
        <source>Analysis</source>
        <translation>Анализ</translation>
    </message>
    <message>
        <source>The point of the error-vs-angle and error-vs-common-points figures</source>
        <translation>Точка для графиков зависимости ошибки от угла и от числа общих точек</translation>
    </message>
    <message>
        <source>Figures for point</source>
        <translation>Графики для точки</translation>
    </message>
    <message>
        <source>Placement heat map</source>
        <translation>Тепловая карта расстановки</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>при переносе</translation>
    </message>
    <message>
        <source>   error of point</source>
        <translation>   ошибка точки</translation>
    </message>
    <message>
        <source>   grid</source>
        <translation>   сетка</translation>
    </message>
    <message>
        <source>Monte Carlo seed</source>
        <translation>Зерно Монте-Карло</translation>
    </message>
    <message>
        <source>coverage probability</source>
        <translation>вероятность охвата</translation>
    </message>
    <message>
        <source>at most trials</source>
        <translation>не более испытаний</translation>
    </message>
    <message>
        <source>Edit dock</source>
        <translation>изменение дока</translation>
    </message>
    <message>
        <source>Edit pre-dock area</source>
        <translation>изменение придоковой зоны</translation>
    </message>
    <message>
        <source>Edit ship pose</source>
        <translation>изменение положения судна</translation>
    </message>
    <message>
        <source>Edit δT</source>
        <translation>изменение δT</translation>
    </message>
    <message>
        <source>Edit station errors</source>
        <translation>изменение ошибок станций</translation>
    </message>
    <message>
        <source>Edit pose errors</source>
        <translation>изменение ошибок положения</translation>
    </message>
    <message>
        <source>Edit drawing errors</source>
        <translation>изменение ошибок чертежа</translation>
    </message>
    <message>
        <source>Edit coverage</source>
        <translation>изменение вероятности охвата</translation>
    </message>
    <message>
        <source>Change distribution</source>
        <translation>смена распределения</translation>
    </message>
    <message>
        <source>Change approach</source>
        <translation>смена схемы</translation>
    </message>
    <message>
        <source>Change analysis</source>
        <translation>изменение анализа</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D-вид</translation>
    </message>
    <message>
        <source>Working area</source>
        <translation>Рабочая зона</translation>
    </message>
    <message>
        <source>Frame the stations and the measured points instead of the whole dock</source>
        <translation>Показать станции и измеряемые точки вместо всего дока</translation>
    </message>
    <message>
        <source>Views</source>
        <translation>Виды</translation>
    </message>
    <message>
        <source>Isometric</source>
        <translation>Изометрия</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Сверху</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>Спереди</translation>
    </message>
    <message>
        <source> Ellipsoids ×</source>
        <translation> Эллипсоиды ×</translation>
    </message>
    <message>
        <source>The 95 % error ellipsoids are drawn this many times larger than they are</source>
        <translation>Эллипсоиды ошибок 95 % рисуются во столько раз крупнее истинных</translation>
    </message>
    <message>
        <source>Copy table</source>
        <translation>Копировать таблицу</translation>
    </message>
    <message>
        <source>Copy the table shown below (tab-separated, with its header)</source>
        <translation>Скопировать таблицу ниже (через табуляцию, с заголовком)</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Экспорт в CSV…</translation>
    </message>
    <message>
        <source>Save the table shown below as CSV</source>
        <translation>Сохранить таблицу ниже в CSV</translation>
    </message>
    <message>
        <source>name</source>
        <translation>имя</translation>
    </message>
    <message>
        <source>x, m</source>
        <translation>x, м</translation>
    </message>
    <message>
        <source>y, m</source>
        <translation>y, м</translation>
    </message>
    <message>
        <source>z, m</source>
        <translation>z, м</translation>
    </message>
    <message>
        <source>base</source>
        <translation>база</translation>
    </message>
    <message>
        <source>corner x1</source>
        <translation>угол x1</translation>
    </message>
    <message>
        <source>y1</source>
        <translation>y1</translation>
    </message>
    <message>
        <source>z1</source>
        <translation>z1</translation>
    </message>
    <message>
        <source>size x1</source>
        <translation>разм. x1</translation>
    </message>
    <message>
        <source>x1</source>
        <translation>x1</translation>
    </message>
    <message>
        <source>stations</source>
        <translation>станции</translation>
    </message>
    <message>
        <source>(heat map point or the first)</source>
        <translation>(точка тепловой карты или первая)</translation>
    </message>
    <message>
        <source>Ellipsoids ×%1</source>
        <translation>Эллипсоиды ×%1</translation>
    </message>
    <message>
        <source>Import measured angles</source>
        <translation>Импорт измеренных углов</translation>
    </message>
    <message>
        <source>Measured angles (*.csv *.tsv *.txt);;All files (*)</source>
        <translation>Измеренные углы (*.csv *.tsv *.txt);;Все файлы (*)</translation>
    </message>
    <message>
        <source>Not imported: %1</source>
        <translation>Не импортировано: %1</translation>
    </message>
    <message>
        <source>cannot read %1: %2</source>
        <translation>не удаётся прочитать %1: %2</translation>
    </message>
    <message>
        <source>%1 has no measured angles</source>
        <translation>в %1 нет измеренных углов</translation>
    </message>
    <message>
        <source>Import measured angles from %1</source>
        <translation>импорт измеренных углов из %1</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n measured angle(s) from %1.</source>
        <translation>
            <numerusform>Импортирован %n измеренный угол из %1.</numerusform>
            <numerusform>Импортировано %n измеренных угла из %1.</numerusform>
            <numerusform>Импортировано %n измеренных углов из %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>Clear measured angles</source>
        <translation>очистка измеренных углов</translation>
    </message>
    <message>
        <source>No measured angles: the intersections use the setting-out angles. Import a CSV file of the angles read on the instruments.</source>
        <translation>Измеренных углов нет: засечки строятся по разбивочным углам. Импортируйте CSV-файл с отсчётами углов на приборах.</translation>
    </message>
    <message>
        <source>The measured angles cannot be read until the study is valid (see below).</source>
        <translation>Измеренные углы нельзя прочитать, пока исследование некорректно (см. ниже).</translation>
    </message>
    <message numerus="yes">
        <source>%n measured angle(s) from %1.</source>
        <translation>
            <numerusform>%n измеренный угол из %1.</numerusform>
            <numerusform>%n измеренных угла из %1.</numerusform>
            <numerusform>%n измеренных углов из %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n measured angle(s), kept in the study.</source>
        <translation>
            <numerusform>%n измеренный угол, хранится в исследовании.</numerusform>
            <numerusform>%n измеренных угла, хранятся в исследовании.</numerusform>
            <numerusform>%n измеренных углов, хранятся в исследовании.</numerusform>
        </translation>
    </message>
    <message>
        <source>Dock</source>
        <translation>Док</translation>
    </message>
</context>
<context>
    <name>Faceplate</name>
    <message>
        <source>Faceplate</source>
        <translation>Панель контура</translation>
    </message>
    <message>
        <source>Click an instrument on the P&amp;ID.</source>
        <translation>Щёлкните прибор на схеме КИПиА.</translation>
    </message>
    <message>
        <source>Manual</source>
        <translation>Ручной</translation>
    </message>
    <message>
        <source>Auto</source>
        <translation>Автомат.</translation>
    </message>
    <message>
        <source>Cascade</source>
        <translation>Каскадный</translation>
    </message>
    <message>
        <source>Set SP</source>
        <translation>Задать SP</translation>
    </message>
    <message>
        <source>Set OP</source>
        <translation>Задать OP</translation>
    </message>
    <message>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <source>Set tuning</source>
        <translation>Применить</translation>
    </message>
    <message>
        <source>Comment for the decision journal (optional)</source>
        <translation>Комментарий в журнал (необязательно)</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Режим</translation>
    </message>
    <message>
        <source>SP</source>
        <translation>SP</translation>
    </message>
    <message>
        <source>OP</source>
        <translation>OP</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>Ti</source>
        <translation>Ti</translation>
    </message>
    <message>
        <source>Td</source>
        <translation>Td</translation>
    </message>
    <message>
        <source>PV</source>
        <translation>PV</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>Границы</translation>
    </message>
    <message>
        <source>operator</source>
        <translation>оператор</translation>
    </message>
    <message>
        <source>Faceplate %1 (PV %2)</source>
        <translation>Контур %1 (PV %2)</translation>
    </message>
    <message>
        <source>Indicator %1</source>
        <translation>Индикатор %1</translation>
    </message>
    <message>
        <source>(no value for this instrument)</source>
        <translation>(нет значения для этого прибора)</translation>
    </message>
    <message>
        <source>low %1, high %2 %3</source>
        <translation>нижн. %1, верхн. %2 %3</translation>
    </message>
</context>
<context>
    <name>LampsWorkspace</name>
    <message>
        <source>daylight halophosphate, 6430 K</source>
        <translation>галофосфатная дневного света, 6430 K</translation>
    </message>
    <message>
        <source>cool white halophosphate, 4230 K</source>
        <translation>галофосфатная холодно-белого света, 4230 K</translation>
    </message>
    <message>
        <source>white halophosphate, 3450 K</source>
        <translation>галофосфатная белого света, 3450 K</translation>
    </message>
    <message>
        <source>warm white halophosphate, 2940 K</source>
        <translation>галофосфатная тепло-белого света, 2940 K</translation>
    </message>
    <message>
        <source>daylight halophosphate, 6350 K</source>
        <translation>галофосфатная дневного света, 6350 K</translation>
    </message>
    <message>
        <source>lite white halophosphate, 4150 K</source>
        <translation>галофосфатная светло-белого света, 4150 K</translation>
    </message>
    <message>
        <source>broadband D65 simulator, 6500 K</source>
        <translation>широкополосная, имитатор D65, 6500 K</translation>
    </message>
    <message>
        <source>broadband D50 simulator, 5000 K</source>
        <translation>широкополосная, имитатор D50, 5000 K</translation>
    </message>
    <message>
        <source>broadband cool white deluxe, 4150 K</source>
        <translation>широкополосная холодно-белого света с улучшенной цветопередачей, 4150 K</translation>
    </message>
    <message>
        <source>narrow tri-band, 5000 K</source>
        <translation>трёхполосная узкополосная, 5000 K</translation>
    </message>
    <message>
        <source>narrow tri-band, 4000 K</source>
        <translation>трёхполосная узкополосная, 4000 K</translation>
    </message>
    <message>
        <source>narrow tri-band, 3000 K</source>
        <translation>трёхполосная узкополосная, 3000 K</translation>
    </message>
    <message>
        <source>incandescent (Planckian 2856 K)</source>
        <translation>лампа накаливания (планковский излучатель, 2856 K)</translation>
    </message>
    <message>
        <source>average daylight, 6504 K</source>
        <translation>средний дневной свет, 6504 K</translation>
    </message>
    <message>
        <source>Colour perception — the eight test colours (reflectance models)</source>
        <translation>Восприятие цвета — восемь образцов цвета (модели спектрального коэффициента отражения)</translation>
    </message>
    <message>
        <source>Lamps</source>
        <translation>Лампы</translation>
    </message>
    <message>
        <source>Double-click a lamp to rename it; drop spectrum files (CSV, TSV, text) here to import them</source>
        <translation>Дважды щёлкните лампу, чтобы переименовать её; перетащите сюда файлы спектров (CSV, TSV, текст), чтобы импортировать их</translation>
    </message>
    <message>
        <source>Add CIE lamp</source>
        <translation>Добавить лампу CIE</translation>
    </message>
    <message>
        <source>CIE %1 — %2</source>
        <translation>CIE %1 — %2</translation>
    </message>
    <message>
        <source>Import spectrum file…</source>
        <translation>Импорт файла спектра…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>Move up</source>
        <translation>Вверх</translation>
    </message>
    <message>
        <source>Move down</source>
        <translation>Вниз</translation>
    </message>
    <message>
        <source>Options</source>
        <translation>Параметры</translation>
    </message>
    <message>
        <source>E — equal-energy white</source>
        <translation>E — равноэнергетический белый</translation>
    </message>
    <message>
        <source>D65 — average daylight</source>
        <translation>D65 — средний дневной свет</translation>
    </message>
    <message>
        <source>The white the dominant wavelength and excitation purity are measured from</source>
        <translation>Точка белого, относительно которой определяются доминирующая длина волны и колориметрическая чистота</translation>
    </message>
    <message>
        <source>Render the eight test colours (sRGB, ΔE00)</source>
        <translation>Показывать восемь образцов цвета (sRGB, ΔE00)</translation>
    </message>
    <message>
        <source>White point</source>
        <translation>Точка белого</translation>
    </message>
    <message>
        <source>Render test colours</source>
        <translation>включение образцов цвета</translation>
    </message>
    <message>
        <source>Do not render test colours</source>
        <translation>отключение образцов цвета</translation>
    </message>
    <message>
        <source>CIE %1</source>
        <translation>CIE %1</translation>
    </message>
    <message>
        <source>Add CIE %1</source>
        <translation>добавление CIE %1</translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation>импорт %1</translation>
    </message>
    <message>
        <source>Import spectrum files</source>
        <translation>Импорт файлов спектров</translation>
    </message>
    <message>
        <source>Spectra (*.csv *.tsv *.txt *.dat);;All files (*)</source>
        <translation>Спектры (*.csv *.tsv *.txt *.dat);;Все файлы (*)</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>удаление %1</translation>
    </message>
    <message>
        <source>Move %1</source>
        <translation>перемещение %1</translation>
    </message>
    <message>
        <source>Rename lamp to %1</source>
        <translation>переименование лампы в %1</translation>
    </message>
    <message>
        <source>White point %1</source>
        <translation>выбор точки белого %1</translation>
    </message>
    <message>
        <source>Spectral MODEL (mercury lines + phosphor bands), not a measurement</source>
        <translation>МОДЕЛЬ спектра (линии ртути + полосы люминофора), а не измерение</translation>
    </message>
    <message>
        <source>No lamp selected.</source>
        <translation>Лампа не выбрана.</translation>
    </message>
    <message>
        <source>Spectrum: CIE standard illuminant %1 (tabulated CIE data)</source>
        <translation>Спектр: стандартный источник CIE %1 (табличные данные CIE)</translation>
    </message>
    <message>
        <source>Spectrum: file %1</source>
        <translation>Спектр: файл %1</translation>
    </message>
    <message>
        <source>%1 at %2 nm</source>
        <translation>%1 с пиком на %2 нм</translation>
    </message>
    <message>
        <source>Spectrum: MODEL (mercury lines + phosphor bands), not a measurement. Bands: %1</source>
        <translation>Спектр: МОДЕЛЬ (линии ртути + полосы люминофора), а не измерение. Полосы: %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>нет</translation>
    </message>
    <message>
        <source>Spectrum: Planckian radiator at %1 K</source>
        <translation>Спектр: планковский излучатель, %1 K</translation>
    </message>
    <message>
        <source>Spectrum: CIE daylight at %1 K</source>
        <translation>Спектр: дневной свет CIE, %1 K</translation>
    </message>
    <message>
        <source>Test colours are not rendered: switch on “Render the eight test colours” in Options.</source>
        <translation>Образцы цвета не отображаются: включите «Показывать восемь образцов цвета» в группе «Параметры».</translation>
    </message>
    <message>
        <source>This run has no lamps, so there are no test colours to show.</source>
        <translation>В этом расчёте нет ламп, поэтому показывать образцы цвета не для чего.</translation>
    </message>
</context>
<context>
    <name>LiveRun</name>
    <message>
        <source>The simulation is not running.</source>
        <translation>Моделирование не запущено.</translation>
    </message>
    <message>
        <source>%1 %2: %3 → %4</source>
        <translation>%1 %2: %3 → %4</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Ready</source>
        <translation>Готово</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <source>&amp;New study</source>
        <translation>&amp;Новое исследование</translation>
    </message>
    <message>
        <source>&amp;Open study…</source>
        <translation>&amp;Открыть исследование…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Открыть не&amp;давние</translation>
    </message>
    <message>
        <source>Open &amp;example</source>
        <translation>Открыть &amp;пример</translation>
    </message>
    <message>
        <source>&amp;Save study</source>
        <translation>&amp;Сохранить исследование</translation>
    </message>
    <message>
        <source>Save study &amp;as…</source>
        <translation>Сохранить исследование &amp;как…</translation>
    </message>
    <message>
        <source>Export &amp;plot…</source>
        <translation>Экспорт &amp;графика…</translation>
    </message>
    <message>
        <source>Export &amp;report (PDF)…</source>
        <translation>Экспорт о&amp;тчёта (PDF)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Выход</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Правка</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Отменить</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Повторить</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Запуск</translation>
    </message>
    <message>
        <source>&amp;Run study</source>
        <translation>&amp;Запустить исследование</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Отмена</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Настройки</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Язык</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Как в системе</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <source>&amp;About Verstak</source>
        <translation>&amp;О программе Verstak</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>О &amp;Qt</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Несохранённые изменения</translation>
    </message>
    <message>
        <source>The %1 study has unsaved changes. Save them first?</source>
        <translation>В исследовании %1 есть несохранённые изменения. Сохранить их?</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>без названия</translation>
    </message>
    <message>
        <source>New study</source>
        <translation>Новое исследование</translation>
    </message>
    <message>
        <source>Open study</source>
        <translation>Открыть исследование</translation>
    </message>
    <message>
        <source>Verstak studies (*.json);;All files (*)</source>
        <translation>Исследования Verstak (*.json);;Все файлы (*)</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Открыто: %1</translation>
    </message>
    <message>
        <source>Cannot open study</source>
        <translation>Не удалось открыть исследование</translation>
    </message>
    <message>
        <source>Cannot save study</source>
        <translation>Не удалось сохранить исследование</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Сохранено: %1</translation>
    </message>
    <message>
        <source>Save study as</source>
        <translation>Сохранить исследование как</translation>
    </message>
    <message>
        <source>Verstak studies (*.json)</source>
        <translation>Исследования Verstak (*.json)</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Экспорт графика</translation>
    </message>
    <message>
        <source>Show a plot first: this tab has no plot in view.</source>
        <translation>Сначала откройте график: на этой вкладке сейчас не показан ни один график.</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>Экспорт отчёта</translation>
    </message>
    <message>
        <source>Run the study first: the report shows the results of the last run.</source>
        <translation>Сначала запустите исследование: в отчёте приводятся результаты последнего расчёта.</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Отчёт записан в %1</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Verstak %1&lt;/h3&gt;&lt;p&gt;An engineering workbench: one workspace per domain on a shared numeric core.&lt;/p&gt;&lt;p&gt;Licence: GPL-3.0-or-later.&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;VTK&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;QCustomPlot&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Eigen&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;SUNDIALS&lt;/td&gt;&lt;td&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;muparser&lt;/td&gt;&lt;td&gt;%7&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;nlohmann/json&lt;/td&gt;&lt;td&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;h3&gt;Verstak %1&lt;/h3&gt;&lt;p&gt;Инженерная рабочая среда: отдельная вкладка для каждой предметной области на общем вычислительном ядре.&lt;/p&gt;&lt;p&gt;Лицензия: GPL-3.0-or-later.&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;VTK&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;QCustomPlot&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Eigen&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;SUNDIALS&lt;/td&gt;&lt;td&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;muparser&lt;/td&gt;&lt;td&gt;%7&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;nlohmann/json&lt;/td&gt;&lt;td&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
        <source>About Verstak</source>
        <translation>О программе Verstak</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Язык</translation>
    </message>
    <message>
        <source>The new language is used from the next start of Verstak.</source>
        <translation>Новый язык будет применён при следующем запуске Verstak.</translation>
    </message>
</context>
<context>
    <name>PointDetailsPanel</name>
    <message>
        <source>Click a point or a station in the 3D view, or choose:</source>
        <translation>Щёлкните точку или станцию в 3D-виде либо выберите:</translation>
    </message>
    <message>
        <source>Run the study to see the numbers of its points.</source>
        <translation>Запустите исследование, чтобы увидеть числа по его точкам.</translation>
    </message>
    <message>
        <source>Point %1</source>
        <translation>Точка %1</translation>
    </message>
    <message>
        <source>Station %1</source>
        <translation>Станция %1</translation>
    </message>
    <message>
        <source>block %1</source>
        <translation>блок %1</translation>
    </message>
    <message>
        <source>drawing x1, y1, z1, m</source>
        <translation>чертёж x1, y1, z1, м</translation>
    </message>
    <message>
        <source>nominal x, y, z (dock), m</source>
        <translation>номинал x, y, z (док), м</translation>
    </message>
    <message>
        <source>Setting-out angles</source>
        <translation>Разбивочные углы</translation>
    </message>
    <message>
        <source>%1: A, φ, °</source>
        <translation>%1: A, φ, °</translation>
    </message>
    <message>
        <source>Intersection of the measured lines of sight</source>
        <translation>Засечка по измеренным визирным лучам</translation>
    </message>
    <message>
        <source>Intersection (setting-out angles: not measured)</source>
        <translation>Засечка (по разбивочным углам: не измерено)</translation>
    </message>
    <message>
        <source>x, y, z, m</source>
        <translation>x, y, z, м</translation>
    </message>
    <message>
        <source>miss distance, mm</source>
        <translation>расхождение лучей, мм</translation>
    </message>
    <message>
        <source>intersection angle γ, °</source>
        <translation>угол засечки γ, °</translation>
    </message>
    <message>
        <source>Deviation from the drawing (ship frame)</source>
        <translation>Отклонение от чертежа (система судна)</translation>
    </message>
    <message>
        <source>dx1, dy1, dz1, mm</source>
        <translation>dx1, dy1, dz1, мм</translation>
    </message>
    <message>
        <source>|d|, mm</source>
        <translation>|d|, мм</translation>
    </message>
    <message>
        <source>Worst case of (7), all sign combinations (dock frame)</source>
        <translation>Наихудший случай по (7), все сочетания знаков (система дока)</translation>
    </message>
    <message>
        <source>%1: min … max, mm</source>
        <translation>%1: мин … макс, мм</translation>
    </message>
    <message>
        <source>First order (dock frame)</source>
        <translation>Первый порядок (система дока)</translation>
    </message>
    <message>
        <source>σ x, y, z, mm</source>
        <translation>σ x, y, z, мм</translation>
    </message>
    <message>
        <source>ellipsoid semi-axes 1σ, mm</source>
        <translation>полуоси эллипсоида 1σ, мм</translation>
    </message>
    <message>
        <source>Monte Carlo, JCGM 101 (dock frame)</source>
        <translation>Монте-Карло, JCGM 101 (система дока)</translation>
    </message>
    <message>
        <source>%1 % interval %2, mm</source>
        <translation>интервал %1 % %2, мм</translation>
    </message>
    <message>
        <source>trials</source>
        <translation>испытаний</translation>
    </message>
    <message>
        <source> (not converged)</source>
        <translation> (не сошлось)</translation>
    </message>
    <message>
        <source>Setting-out angles of its points</source>
        <translation>Разбивочные углы её точек</translation>
    </message>
    <message>
        <source>tie of base %1: rms residual, mm</source>
        <translation>привязка базы %1: СКО невязки, мм</translation>
    </message>
    <message>
        <source>measured ties</source>
        <translation>измеренных связей</translation>
    </message>
    <message>
        <source>none (no measured angles from both bases)</source>
        <translation>нет (нет углов, измеренных с обеих баз)</translation>
    </message>
    <message>
        <source>Common point %1</source>
        <translation>Общая точка %1</translation>
    </message>
</context>
<context>
    <name>ResultsView</name>
    <message>
        <source>Copy table</source>
        <translation>Копировать таблицу</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Экспорт в CSV…</translation>
    </message>
    <message>
        <source>Export table</source>
        <translation>Экспорт таблицы</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>There is no table &quot;%1&quot;.</source>
        <translation>Таблицы «%1» нет.</translation>
    </message>
</context>
<context>
    <name>SceneRenderer</name>
    <message>
        <source>3D scenes need an X display to render (DISPLAY is not set); run under xvfb-run for headless use.</source>
        <translation>Для отрисовки 3D-сцен нужен X-дисплей (переменная DISPLAY не задана); для работы без дисплея запускайте программу через xvfb-run.</translation>
    </message>
    <message>
        <source>Cannot connect to the X display &quot;%1&quot; to render the 3D scene.</source>
        <translation>Не удаётся подключиться к X-дисплею «%1» для отрисовки 3D-сцены.</translation>
    </message>
    <message>
        <source>The X display &quot;%1&quot; has no OpenGL (GLX) support; cannot render the 3D scene.</source>
        <translation>X-дисплей «%1» не поддерживает OpenGL (GLX); отрисовать 3D-сцену невозможно.</translation>
    </message>
    <message>
        <source>Cannot render a 3D scene into an empty image (%1 × %2).</source>
        <translation>Невозможно отрисовать 3D-сцену в пустое изображение (%1 × %2).</translation>
    </message>
    <message>
        <source>OpenGL 3.2 is not available for rendering the 3D scene: %1</source>
        <translation>OpenGL 3.2 недоступен для отрисовки 3D-сцены: %1</translation>
    </message>
    <message>
        <source>VTK could not render the 3D scene: %1</source>
        <translation>VTK не удалось отрисовать 3D-сцену: %1</translation>
    </message>
    <message>
        <source>no image was produced</source>
        <translation>изображение не получено</translation>
    </message>
</context>
<context>
    <name>SchemeComparison</name>
    <message>
        <source>Combined scheme</source>
        <translation>Комбинированная схема</translation>
    </message>
    <message>
        <source>Feedback only</source>
        <translation>Только обратная связь</translation>
    </message>
</context>
<context>
    <name>SdreWorkspace</name>
    <message>
        <source>Plant  dx/dt = f(x) + B(x)·u,  f(x) = A(x)·x</source>
        <translation>Объект управления  dx/dt = f(x) + B(x)·u,  f(x) = A(x)·x</translation>
    </message>
    <message>
        <source>Drift f(x): one expression per state in x1…xn (muparser syntax: sin, cos, sqrt, ^, a ? b : c)</source>
        <translation>Дрейф f(x): по одному выражению от x1…xn на каждую переменную состояния (синтаксис muparser: sin, cos, sqrt, ^, a ? b : c)</translation>
    </message>
    <message>
        <source>State-dependent coefficients A(x) with A(x)·x = f(x); must keep (A, B) controllable</source>
        <translation>Зависящие от состояния коэффициенты A(x), такие что A(x)·x = f(x); пара (A, B) должна оставаться управляемой</translation>
    </message>
    <message>
        <source>Input matrix B(x)</source>
        <translation>Матрица входов B(x)</translation>
    </message>
    <message>
        <source>States n</source>
        <translation>Число состояний n</translation>
    </message>
    <message>
        <source>Inputs r</source>
        <translation>Число входов r</translation>
    </message>
    <message>
        <source>f(x)</source>
        <translation>f(x)</translation>
    </message>
    <message>
        <source>A(x)</source>
        <translation>A(x)</translation>
    </message>
    <message>
        <source>B(x)</source>
        <translation>B(x)</translation>
    </message>
    <message>
        <source>Cost  J = ½∫(xᵀQx + uᵀRu) dt</source>
        <translation>Функционал качества  J = ½∫(xᵀQx + uᵀRu) dt</translation>
    </message>
    <message>
        <source>Q ≥ 0</source>
        <translation>Q ≥ 0</translation>
    </message>
    <message>
        <source>R &gt; 0</source>
        <translation>R &gt; 0</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Моделирование</translation>
    </message>
    <message>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <source>BDF (stiff)</source>
        <translation>BDF (жёсткие задачи)</translation>
    </message>
    <message>
        <source>Adams (non-stiff)</source>
        <translation>Адамса (нежёсткие задачи)</translation>
    </message>
    <message>
        <source>x(0)</source>
        <translation>x(0)</translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation>Горизонт</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Число отсчётов</translation>
    </message>
    <message>
        <source>Integrator</source>
        <translation>Интегратор</translation>
    </message>
    <message>
        <source>Relative tolerance</source>
        <translation>Относительный допуск</translation>
    </message>
    <message>
        <source>Controllers</source>
        <translation>Регуляторы</translation>
    </message>
    <message>
        <source>   gradient gain γ</source>
        <translation>   градиентный коэффициент γ</translation>
    </message>
    <message>
        <source>Edit f(x)</source>
        <translation>изменение f(x)</translation>
    </message>
    <message>
        <source>Edit A(x)</source>
        <translation>изменение A(x)</translation>
    </message>
    <message>
        <source>Edit B(x)</source>
        <translation>изменение B(x)</translation>
    </message>
    <message>
        <source>Edit Q</source>
        <translation>изменение Q</translation>
    </message>
    <message>
        <source>Edit R</source>
        <translation>изменение R</translation>
    </message>
    <message>
        <source>Edit x(0)</source>
        <translation>изменение x(0)</translation>
    </message>
    <message>
        <source>Change horizon</source>
        <translation>изменение горизонта</translation>
    </message>
    <message>
        <source>Change samples</source>
        <translation>изменение числа отсчётов</translation>
    </message>
    <message>
        <source>Change integrator</source>
        <translation>выбор интегратора</translation>
    </message>
    <message>
        <source>Change tolerance</source>
        <translation>изменение допуска</translation>
    </message>
    <message>
        <source>Change γ</source>
        <translation>изменение γ</translation>
    </message>
    <message>
        <source>Choose controllers</source>
        <translation>выбор регуляторов</translation>
    </message>
    <message>
        <source>dxᵢ/dt drift</source>
        <translation>дрейф dxᵢ/dt</translation>
    </message>
    <message>
        <source>value</source>
        <translation>значение</translation>
    </message>
    <message>
        <source>Change dimensions</source>
        <translation>изменение размерностей</translation>
    </message>
    <message>
        <source>SDRE</source>
        <translation>SDRE</translation>
    </message>
    <message>
        <source>Full SDRE</source>
        <translation>Полный SDRE</translation>
    </message>
    <message>
        <source>The state-dependent Riccati equation is solved at every step</source>
        <translation>Уравнение Риккати с зависящими от состояния коэффициентами решается на каждом шаге</translation>
    </message>
    <message>
        <source>Suboptimal S0 + s(t)</source>
        <translation>Субоптимальный S0 + s(t)</translation>
    </message>
    <message>
        <source>The article&apos;s method: S0 from x(0), s(t) by the gradient law</source>
        <translation>Метод статьи: S0 по x(0), s(t) по градиентному закону</translation>
    </message>
    <message>
        <source>LQR at x = 0</source>
        <translation>LQR в точке x = 0</translation>
    </message>
    <message>
        <source>Constant-gain LQR on the linearisation at the origin</source>
        <translation>LQR с постоянным коэффициентом по линеаризации в начале координат</translation>
    </message>
</context>
<context>
    <name>TaskProgressPanel</name>
    <message>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Готово</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Завершено</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>Отменено</translation>
    </message>
</context>
<context>
    <name>TaskRunner</name>
    <message>
        <source>Done</source>
        <translation>Готово</translation>
    </message>
</context>
<context>
    <name>ToolEditor</name>
    <message numerus="yes">
        <source>%1
%n arm(s)</source>
        <translation>
            <numerusform>%1
%n рука</numerusform>
            <numerusform>%1
%n руки</numerusform>
            <numerusform>%1
%n рук</numerusform>
        </translation>
    </message>
    <message>
        <source>Robot of %1: %2 arm(s), ω = %3 rad/s, pick %4 s, place %5 s</source>
        <translation>Робот %1: рук — %2, ω = %3 рад/с, захват %4 с, укладка %5 с</translation>
    </message>
    <message>
        <source>Port %1:%2 (free)</source>
        <translation>Порт %1:%2 (свободен)</translation>
    </message>
    <message>
        <source>IN</source>
        <translation>ВХОД</translation>
    </message>
    <message>
        <source>Input load lock (the whole lot, in launch order)</source>
        <translation>Входной шлюз загрузки (вся партия в порядке запуска)</translation>
    </message>
    <message>
        <source>OUT</source>
        <translation>ВЫХОД</translation>
    </message>
    <message>
        <source>Output load lock</source>
        <translation>Выходной шлюз загрузки</translation>
    </message>
    <message>
        <source>Link buffer %1: holds one wafer, dwell %2 s</source>
        <translation>Буфер связи %1: вмещает одну пластину, выдержка %2 с</translation>
    </message>
    <message>
        <source>type %1 step %2 (%3 s)</source>
        <translation>тип %1, шаг %2 (%3 с)</translation>
    </message>
    <message>
        <source>Module %1 at port %2:%3 — %4. Drag it onto another port to move or swap it.</source>
        <translation>Модуль %1 у порта %2:%3 — %4. Перетащите его на другой порт, чтобы переместить или поменять местами.</translation>
    </message>
    <message>
        <source>not used by any recipe</source>
        <translation>не используется ни одним рецептом</translation>
    </message>
</context>
<context>
    <name>VtkView</name>
    <message>
        <source>Reset camera</source>
        <translation>Сбросить камеру</translation>
    </message>
    <message>
        <source>Fit the whole scene into the view</source>
        <translation>Вписать всю сцену в область просмотра</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>Спереди</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Сзади</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Слева</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Справа</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Сверху</translation>
    </message>
    <message>
        <source>Bottom</source>
        <translation>Снизу</translation>
    </message>
    <message>
        <source>Isometric</source>
        <translation>Изометрия</translation>
    </message>
    <message>
        <source>Parallel projection</source>
        <translation>Параллельная проекция</translation>
    </message>
    <message>
        <source>Switch between parallel and perspective projection</source>
        <translation>Переключение между параллельной и перспективной проекцией</translation>
    </message>
    <message>
        <source>Save screenshot…</source>
        <translation>Сохранить снимок экрана…</translation>
    </message>
    <message>
        <source>Save the view as an image</source>
        <translation>Сохранить вид как изображение</translation>
    </message>
    <message>
        <source>Standard view</source>
        <translation>Стандартный вид</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>Сохранить снимок экрана</translation>
    </message>
    <message>
        <source>PNG images (*.png);;JPEG images (*.jpg *.jpeg)</source>
        <translation>Изображения PNG (*.png);;Изображения JPEG (*.jpg *.jpeg)</translation>
    </message>
    <message>
        <source>Could not save the screenshot to %1.</source>
        <translation>Не удалось сохранить снимок экрана в %1.</translation>
    </message>
    <message>
        <source>The 3D view cannot use this OpenGL context (VTK needs OpenGL 3.2): %1</source>
        <translation>3D-вид не может использовать этот контекст OpenGL (для VTK требуется OpenGL 3.2): %1</translation>
    </message>
    <message>
        <source>initialisation failed</source>
        <translation>ошибка инициализации</translation>
    </message>
</context>
<context>
    <name>Workspace</name>
    <message>
        <source>Run finished</source>
        <translation>Расчёт завершён</translation>
    </message>
    <message>
        <source>Running %1…</source>
        <translation>Расчёт %1…</translation>
    </message>
    <message>
        <source>Run the study first: the report shows the results of the last run.</source>
        <translation>Сначала запустите исследование: в отчёте приводятся результаты последнего расчёта.</translation>
    </message>
    <message>
        <source>Examples…</source>
        <translation>Примеры…</translation>
    </message>
    <message>
        <source>Study</source>
        <translation>Исследование</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Название</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Описание</translation>
    </message>
    <message>
        <source>Rename study</source>
        <translation>переименование исследования</translation>
    </message>
    <message>
        <source>Edit description</source>
        <translation>изменение описания</translation>
    </message>
    <message>
        <source>Run  (F5)</source>
        <translation>Запуск  (F5)</translation>
    </message>
    <message>
        <source>✓ The study is valid.</source>
        <translation>✓ Исследование корректно.</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Не применено: %1</translation>
    </message>
    <message>
        <source>The run failed: %1</source>
        <translation>Расчёт завершился ошибкой: %1</translation>
    </message>
</context>
<context>
    <name>core</name>
    <message>
        <source>Best layout found</source>
        <translation>Лучшая найденная компоновка</translation>
    </message>
    <message>
        <source>Cluster — multicluster tool layout and launch schedule</source>
        <translation>Кластер — компоновка многокластерной установки и порядок запуска</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Описание</translation>
    </message>
    <message>
        <source>Dispatching rule</source>
        <translation>Правило диспетчеризации</translation>
    </message>
    <message>
        <source>Layout search</source>
        <translation>Поиск компоновки</translation>
    </message>
    <message>
        <source>Layout search: lower bound and best lot time per layout index</source>
        <translation>Поиск компоновки: нижняя граница и лучшее время партии по номеру компоновки</translation>
    </message>
    <message>
        <source>Layouts of the search</source>
        <translation>Компоновки поиска</translation>
    </message>
    <message>
        <source>Load locks</source>
        <translation>Шлюзы загрузки</translation>
    </message>
    <message>
        <source>Lot time per layout (markers: min, max, lower bound)</source>
        <translation>Время партии по компоновкам (маркеры: мин., макс., нижняя граница)</translation>
    </message>
    <message>
        <source>Lot times over launch orders (step outline of the histogram)</source>
        <translation>Время партии по порядкам запуска (ступенчатый контур гистограммы)</translation>
    </message>
    <message>
        <source>Move model</source>
        <translation>Модель переноса</translation>
    </message>
    <message>
        <source>Schedule search</source>
        <translation>Поиск расписания</translation>
    </message>
    <message>
        <source>Searched layout indices</source>
        <translation>Номера просмотренных компоновок</translation>
    </message>
    <message>
        <source>Simulation step bound</source>
        <translation>Предел шагов моделирования</translation>
    </message>
    <message>
        <source>Study</source>
        <translation>Исследование</translation>
    </message>
    <message>
        <source>a layout is pruned when its lower bound exceeds the base layout&apos;s best lot time</source>
        <translation>компоновка отсекается, если её нижняя граница больше лучшего времени партии базовой компоновки</translation>
    </message>
    <message>
        <source>best lot time (evaluated layouts)</source>
        <translation>лучшее время партии (рассчитанные компоновки)</translation>
    </message>
    <message>
        <source>best lot time, s</source>
        <translation>лучшее время партии, с</translation>
    </message>
    <message>
        <source>best order</source>
        <translation>лучший порядок</translation>
    </message>
    <message>
        <source>bottleneck of the bound</source>
        <translation>узкое место границы</translation>
    </message>
    <message>
        <source>its lower bound, s</source>
        <translation>её нижняя граница, с</translation>
    </message>
    <message>
        <source>launch orders</source>
        <translation>порядки запуска</translation>
    </message>
    <message>
        <source>layout index</source>
        <translation>номер компоновки</translation>
    </message>
    <message>
        <source>layouts evaluated / pruned / deadlocked</source>
        <translation>компоновок рассчитано / отсечено / с взаимоблокировкой</translation>
    </message>
    <message>
        <source>lot time, s</source>
        <translation>время партии, с</translation>
    </message>
    <message>
        <source>lower bound</source>
        <translation>нижняя граница</translation>
    </message>
    <message>
        <source>lower bound, s</source>
        <translation>нижняя граница, с</translation>
    </message>
    <message>
        <source>max lot time</source>
        <translation>макс. время партии</translation>
    </message>
    <message>
        <source>max lot time, s</source>
        <translation>макс. время партии, с</translation>
    </message>
    <message>
        <source>min bound over the range, s</source>
        <translation>мин. граница по диапазону, с</translation>
    </message>
    <message>
        <source>min lot time</source>
        <translation>мин. время партии</translation>
    </message>
    <message>
        <source>min lot time, s</source>
        <translation>мин. время партии, с</translation>
    </message>
    <message>
        <source>min/max lot time, best and worst order, histogram, lower bound, Gantt events</source>
        <translation>мин./макс. время партии, лучший и худший порядок, гистограмма, нижняя граница, события Ганта</translation>
    </message>
    <message>
        <source>no pruning (base deadlocks)</source>
        <translation>без отсечения (базовая компоновка блокируется)</translation>
    </message>
    <message>
        <source>none of the searched layouts can finish the lot</source>
        <translation>ни одна из просмотренных компоновок не может завершить партию</translation>
    </message>
    <message>
        <source>pruned above (base layout&apos;s lot time), s</source>
        <translation>порог отсечения (время партии базовой компоновки), с</translation>
    </message>
    <message>
        <source>random-restart local search</source>
        <translation>локальный поиск со случайными перезапусками</translation>
    </message>
    <message>
        <source>routes (module(ring))</source>
        <translation>маршруты (модуль(кольцо))</translation>
    </message>
    <message>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
    <message>
        <source>worst order</source>
        <translation>худший порядок</translation>
    </message>
    <message>
        <source>Column — ethanolamine rectification control</source>
        <translation>Колонна — управление ректификацией этаноламинов</translation>
    </message>
    <message>
        <source>Combined scheme against feedback alone</source>
        <translation>Комбинированная схема в сравнении с одной обратной связью</translation>
    </message>
    <message>
        <source>Disturbance: feed MEA fraction Xf (analyser)</source>
        <translation>Возмущение: доля МЭА в питании Xf (анализатор)</translation>
    </message>
    <message>
        <source>Disturbance: feed flow F (transmitted)</source>
        <translation>Возмущение: расход питания F (датчик)</translation>
    </message>
    <message>
        <source>Regulation violations</source>
        <translation>Нарушения регулирования</translation>
    </message>
    <message>
        <source>controller sample</source>
        <translation>такт регулятора</translation>
    </message>
    <message>
        <source>duration, min</source>
        <translation>длительность, мин</translation>
    </message>
    <message>
        <source>end, h</source>
        <translation>конец, ч</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>предел</translation>
    </message>
    <message>
        <source>material balance closure (relative)</source>
        <translation>невязка материального баланса (относительная)</translation>
    </message>
    <message>
        <source>peak</source>
        <translation>пик</translation>
    </message>
    <message>
        <source>purities, steam per tonne, time out of spec, material balance closure</source>
        <translation>чистота продуктов, пар на тонну, время вне норм, невязка материального баланса</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation>величина</translation>
    </message>
    <message>
        <source>regulation violations</source>
        <translation>нарушения регулирования</translation>
    </message>
    <message>
        <source>scenario duration</source>
        <translation>длительность сценария</translation>
    </message>
    <message>
        <source>scheme</source>
        <translation>схема</translation>
    </message>
    <message>
        <source>side</source>
        <translation>сторона</translation>
    </message>
    <message>
        <source>start, h</source>
        <translation>начало, ч</translation>
    </message>
    <message>
        <source>tag</source>
        <translation>тег</translation>
    </message>
    <message>
        <source>time, h</source>
        <translation>время, ч</translation>
    </message>
    <message>
        <source>Dock — ship structure measurement with theodolites</source>
        <translation>Док — измерение корпусных конструкций теодолитами</translation>
    </message>
    <message>
        <source>Dock, blocks, stations and lines of sight</source>
        <translation>Док, секции, станции и визирные лучи</translation>
    </message>
    <message>
        <source>Horizontal intersection error vs intersection angle γ</source>
        <translation>Горизонтальная погрешность засечки в зависимости от угла засечки γ</translation>
    </message>
    <message>
        <source>Intersection, deviation from the drawing (ship frame) and errors (dock frame)</source>
        <translation>Засечка, отклонение от чертежа (судовая система) и погрешности (доковая система)</translation>
    </message>
    <message>
        <source>Monte Carlo seed</source>
        <translation>Зерно Монте-Карло</translation>
    </message>
    <message>
        <source>Placement heat map</source>
        <translation>Тепловая карта расстановки</translation>
    </message>
    <message>
        <source>Setting-out angles</source>
        <translation>Разбивочные углы</translation>
    </message>
    <message>
        <source>best position</source>
        <translation>лучшее положение</translation>
    </message>
    <message>
        <source>cannot sight the point</source>
        <translation>точка не видна</translation>
    </message>
    <message>
        <source>common points</source>
        <translation>общие точки</translation>
    </message>
    <message>
        <source>dock floor</source>
        <translation>дно дока</translation>
    </message>
    <message>
        <source>dock walls</source>
        <translation>стенки дока</translation>
    </message>
    <message>
        <source>error, mm</source>
        <translation>погрешность, мм</translation>
    </message>
    <message>
        <source>geodetic network</source>
        <translation>геодезическая сеть</translation>
    </message>
    <message>
        <source>isolated bases (Helmert tie)</source>
        <translation>изолированные базисы (привязка Гельмерта)</translation>
    </message>
    <message>
        <source>lines of sight</source>
        <translation>визирные лучи</translation>
    </message>
    <message>
        <source>miss, mm</source>
        <translation>промах, мм</translation>
    </message>
    <message>
        <source>placement heat map</source>
        <translation>тепловая карта расстановки</translation>
    </message>
    <message>
        <source>point error √tr C, mm</source>
        <translation>погрешность точки √tr C, мм</translation>
    </message>
    <message>
        <source>pose a, b, c (m)</source>
        <translation>положение a, b, c (м)</translation>
    </message>
    <message>
        <source>pose ψ, ϑ, γ (°)</source>
        <translation>ориентация ψ, ϑ, γ (°)</translation>
    </message>
    <message>
        <source>pre-dock area</source>
        <translation>площадка перед доком</translation>
    </message>
    <message>
        <source>station error limits (mm)</source>
        <translation>пределы погрешностей станций (мм)</translation>
    </message>
    <message>
        <source>worst case max |Δ|</source>
        <translation>наихудший случай max |Δ|</translation>
    </message>
    <message>
        <source>worst x, mm</source>
        <translation>наихудшая x, мм</translation>
    </message>
    <message>
        <source>worst y, mm</source>
        <translation>наихудшая y, мм</translation>
    </message>
    <message>
        <source>worst z, mm</source>
        <translation>наихудшая z, мм</translation>
    </message>
    <message>
        <source>σ x/y/z lin, mm</source>
        <translation>σ x/y/z лин., мм</translation>
    </message>
    <message>
        <source>√tr C (first order)</source>
        <translation>√tr C (первый порядок)</translation>
    </message>
    <message>
        <source>Rhs,hj (rad)</source>
        <translation>Rhs,hj (рад)</translation>
    </message>
    <message>
        <source>a&apos; / C&apos;ref (normalised)</source>
        <translation>a&apos; / C&apos;эт (нормированная)</translation>
    </message>
    <message>
        <source>a&apos; ref</source>
        <translation>a&apos; эталон</translation>
    </message>
    <message>
        <source>a&apos; test</source>
        <translation>a&apos; испыт.</translation>
    </message>
    <message>
        <source>b&apos; / C&apos;ref (normalised)</source>
        <translation>b&apos; / C&apos;эт (нормированная)</translation>
    </message>
    <message>
        <source>b&apos; ref</source>
        <translation>b&apos; эталон</translation>
    </message>
    <message>
        <source>b&apos; test</source>
        <translation>b&apos; испыт.</translation>
    </message>
    <message>
        <source>complementary wavelength</source>
        <translation>дополнительная длина волны</translation>
    </message>
    <message>
        <source>dominant wavelength</source>
        <translation>доминирующая длина волны</translation>
    </message>
    <message>
        <source>excitation purity</source>
        <translation>колориметрическая чистота</translation>
    </message>
    <message>
        <source>flux / measured P</source>
        <translation>поток / измеренная P</translation>
    </message>
    <message>
        <source>hue angle</source>
        <translation>угол цветового тона</translation>
    </message>
    <message>
        <source>luminous flux</source>
        <translation>световой поток</translation>
    </message>
    <message>
        <source>method / note</source>
        <translation>метод / примечание</translation>
    </message>
    <message>
        <source>out of sRGB gamut</source>
        <translation>вне охвата sRGB</translation>
    </message>
    <message>
        <source>peak wavelength</source>
        <translation>длина волны максимума</translation>
    </message>
    <message>
        <source>power factor</source>
        <translation>коэффициент мощности</translation>
    </message>
    <message>
        <source>relative spectral power</source>
        <translation>относительная спектральная мощность</translation>
    </message>
    <message>
        <source>relative spectrum: no flux</source>
        <translation>относительный спектр: потока нет</translation>
    </message>
    <message>
        <source>sRGB under lamp</source>
        <translation>sRGB при лампе</translation>
    </message>
    <message>
        <source>sRGB under reference</source>
        <translation>sRGB при эталоне</translation>
    </message>
    <message>
        <source>test colour sample</source>
        <translation>контрольный образец цвета</translation>
    </message>
    <message>
        <source>test colour sample i</source>
        <translation>контрольный образец цвета i</translation>
    </message>
    <message>
        <source>wavelength λ, nm</source>
        <translation>длина волны λ, нм</translation>
    </message>
    <message>
        <source>x̄(λ) / max z̄</source>
        <translation>x̄(λ) / max z̄</translation>
    </message>
    <message>
        <source>z̄(λ) / max z̄</source>
        <translation>z̄(λ) / max z̄</translation>
    </message>
    <message>
        <source>ȳ(λ) / max z̄</source>
        <translation>ȳ(λ) / max z̄</translation>
    </message>
    <message>
        <source>Article</source>
        <translation>Статья</translation>
    </message>
    <message>
        <source>Derived columns recomputed from the printed inputs (interval arithmetic on ±½ unit of the last digit)</source>
        <translation>Производные столбцы, пересчитанные по опубликованным исходным данным (интервальная арифметика на ±½ единицы последнего разряда)</translation>
    </message>
    <message>
        <source>Lamps side by side</source>
        <translation>Сравнение ламп</translation>
    </message>
    <message>
        <source>Lamps — fluorescent lamp spectra and colour rendering</source>
        <translation>Лампы — спектры люминесцентных ламп и цветопередача</translation>
    </message>
    <message>
        <source>MODEL (mercury lines + phosphor bands), not a measurement</source>
        <translation>МОДЕЛЬ (линии ртути + полосы люминофора), не измерение</translation>
    </message>
    <message>
        <source>Methods</source>
        <translation>Методы</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Примечания</translation>
    </message>
    <message>
        <source>P measured / declared</source>
        <translation>P измеренная / заявленная</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Отсчёты</translation>
    </message>
    <message>
        <source>Spectrum</source>
        <translation>Спектр</translation>
    </message>
    <message>
        <source>Test colours</source>
        <translation>Контрольные цвета</translation>
    </message>
    <message>
        <source>White point (dominant wavelength)</source>
        <translation>Белая точка (доминирующая длина волны)</translation>
    </message>
    <message>
        <source>absolute, W/nm</source>
        <translation>абсолютный, Вт/нм</translation>
    </message>
    <message>
        <source>allowed range</source>
        <translation>допустимый диапазон</translation>
    </message>
    <message>
        <source>article&apos;s declared/measured tables</source>
        <translation>заявленные и измеренные таблицы статьи</translation>
    </message>
    <message>
        <source>cos φ = P/(U·I) recomputed</source>
        <translation>cos φ = P/(U·I), пересчёт</translation>
    </message>
    <message>
        <source>declared efficacy, lm/W</source>
        <translation>заявленная световая отдача, лм/Вт</translation>
    </message>
    <message>
        <source>dominant λ, nm</source>
        <translation>доминирующая λ, нм</translation>
    </message>
    <message>
        <source>efficacy declared, lm/W</source>
        <translation>световая отдача заявленная, лм/Вт</translation>
    </message>
    <message>
        <source>efficacy measured (flux/P), lm/W</source>
        <translation>световая отдача измеренная (поток/P), лм/Вт</translation>
    </message>
    <message>
        <source>efficacy, lm/W</source>
        <translation>световая отдача, лм/Вт</translation>
    </message>
    <message>
        <source>flux measured / declared</source>
        <translation>поток измеренный / заявленный</translation>
    </message>
    <message>
        <source>flux, lm</source>
        <translation>поток, лм</translation>
    </message>
    <message>
        <source>life, h</source>
        <translation>срок службы, ч</translation>
    </message>
    <message>
        <source>Accumulated cost J(t) = ½∫(xᵀQx + uᵀRu)dt</source>
        <translation>Накопленный критерий J(t) = ½∫(xᵀQx + uᵀRu)dt</translation>
    </message>
    <message>
        <source>Closed-loop spectral abscissa max Re λ(A(x) − B(x)K(x))</source>
        <translation>Спектральная абсцисса замкнутой системы max Re λ(A(x) − B(x)K(x))</translation>
    </message>
    <message>
        <source>Control u(t)</source>
        <translation>Управление u(t)</translation>
    </message>
    <message>
        <source>Controllers</source>
        <translation>Регуляторы</translation>
    </message>
    <message>
        <source>Controllers compared</source>
        <translation>Сравнение регуляторов</translation>
    </message>
    <message>
        <source>Hamiltonian H(t) along the path</source>
        <translation>Гамильтониан H(t) вдоль траектории</translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation>Горизонт</translation>
    </message>
    <message>
        <source>Integrator</source>
        <translation>Интегратор</translation>
    </message>
    <message>
        <source>Plant</source>
        <translation>Объект</translation>
    </message>
    <message>
        <source>SDRE — optimal and suboptimal control</source>
        <translation>SDRE — оптимальное и субоптимальное управление</translation>
    </message>
    <message>
        <source>State x(t)</source>
        <translation>Состояние x(t)</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Предупреждения</translation>
    </message>
    <message>
        <source>compare trajectories, cost J, Hamiltonian H and closed-loop eigenvalues</source>
        <translation>сравнение траекторий, критерия J, гамильтониана H и собственных значений замкнутой системы</translation>
    </message>
    <message>
        <source>final |x|</source>
        <translation>конечная |x|</translation>
    </message>
    <message>
        <source>max Re λ</source>
        <translation>max Re λ</translation>
    </message>
    <message>
        <source>max |H|</source>
        <translation>max |H|</translation>
    </message>
    <message>
        <source>max |u|</source>
        <translation>max |u|</translation>
    </message>
    <message>
        <source>not settled</source>
        <translation>не установилось</translation>
    </message>
    <message>
        <source>field</source>
        <translation>поле</translation>
    </message>
    <message>
        <source>index</source>
        <translation>номер</translation>
    </message>
    <message>
        <source>layout</source>
        <translation>компоновка</translation>
    </message>
    <message>
        <source>status</source>
        <translation>состояние</translation>
    </message>
    <message>
        <source>value</source>
        <translation>значение</translation>
    </message>
    <message>
        <source>point</source>
        <translation>точка</translation>
    </message>
    <message>
        <source>station</source>
        <translation>станция</translation>
    </message>
    <message>
        <source>note</source>
        <translation>примечание</translation>
    </message>
    <message>
        <source>controller</source>
        <translation>регулятор</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>предупреждение</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Verstak engineering workbench</source>
        <translation>Verstak — инженерная рабочая среда</translation>
    </message>
    <message>
        <source>Study files to open.</source>
        <translation>Файлы исследований, которые нужно открыть.</translation>
    </message>
</context>
<context>
    <name>verstak</name>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Не удалось записать %1: %2</translation>
    </message>
    <message>
        <source>series %1 has %2 x values but %3 y values</source>
        <translation>ряд %1: число значений x (%2) не совпадает с числом значений y (%3)</translation>
    </message>
    <message>
        <source>series %1 point %2 is not finite</source>
        <translation>ряд %1, точка %2: значение не является конечным числом</translation>
    </message>
    <message>
        <source>series %1 point %2 has y = %3, which a logarithmic axis cannot show</source>
        <translation>ряд %1, точка %2: значение y = %3 невозможно отобразить на логарифмической оси</translation>
    </message>
    <message>
        <source>series %1 has colour &apos;%2&apos;, expected #rrggbb</source>
        <translation>ряд %1: цвет «%2», ожидается формат #rrggbb</translation>
    </message>
    <message>
        <source>figure &apos;%1&apos;: %2</source>
        <translation>рисунок «%1»: %2</translation>
    </message>
    <message>
        <source>Cannot create the directory %1</source>
        <translation>Не удалось создать каталог %1</translation>
    </message>
    <message>
        <source>Exporting figures as images needs a QApplication (e.g. on the offscreen platform)</source>
        <translation>Для экспорта рисунков в изображения нужен QApplication (например, на платформе offscreen)</translation>
    </message>
    <message>
        <source>Unknown figure format &apos;%1&apos; (expected png, svg, pdf or csv)</source>
        <translation>Неизвестный формат рисунка «%1» (ожидается png, svg, pdf или csv)</translation>
    </message>
</context>
<context>
    <name>verstak::GanttView</name>
    <message>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
    <message>
        <source>waiting</source>
        <translation>ожидание</translation>
    </message>
    <message>
        <source>Copy image to clipboard</source>
        <translation>Копировать изображение в буфер обмена</translation>
    </message>
    <message>
        <source>%1 … %2 s (%3 s)</source>
        <translation>%1 … %2 с (%3 с)</translation>
    </message>
    <message>
        <source>bottleneck (highest utilisation)</source>
        <translation>узкое место (наибольшая загрузка)</translation>
    </message>
    <message>
        <source> — bottleneck: %1 (%2)</source>
        <translation> — узкое место: %1 (%2)</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Сбросить вид</translation>
    </message>
    <message>
        <source>Export image…</source>
        <translation>Экспорт изображения…</translation>
    </message>
    <message>
        <source>Export bars as CSV…</source>
        <translation>Экспорт полос в CSV…</translation>
    </message>
    <message>
        <source>Cannot render a %1×%2 image</source>
        <translation>Не удалось отрисовать изображение %1×%2</translation>
    </message>
    <message>
        <source>Export bars as CSV</source>
        <translation>Экспорт полос в CSV</translation>
    </message>
</context>
<context>
    <name>verstak::PidScene</name>
    <message>
        <source>Zoom to fit</source>
        <translation>Показать целиком</translation>
    </message>
    <message>
        <source>Export diagram…</source>
        <translation>Экспорт схемы…</translation>
    </message>
    <message>
        <source>Export diagram</source>
        <translation>Экспорт схемы</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG vector image (*.svg);;PDF document (*.pdf)</source>
        <translation>Изображение PNG (*.png);;Векторное изображение SVG (*.svg);;Документ PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Не удалось записать %1: %2</translation>
    </message>
    <message>
        <source>the diagram is empty</source>
        <translation>схема пуста</translation>
    </message>
    <message>
        <source>Process diagram</source>
        <translation>Технологическая схема</translation>
    </message>
    <message>
        <source>cannot open the file</source>
        <translation>не удалось открыть файл</translation>
    </message>
    <message>
        <source>rendering failed</source>
        <translation>ошибка отрисовки</translation>
    </message>
    <message>
        <source>unknown format &apos;%1&apos; (png, svg or pdf)</source>
        <translation>неизвестный формат «%1» (png, svg или pdf)</translation>
    </message>
</context>
<context>
    <name>verstak::PlotView</name>
    <message>
        <source>series %1</source>
        <translation>ряд %1</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Сбросить вид</translation>
    </message>
    <message>
        <source>Rescale the axes to show all visible data (double-click)</source>
        <translation>Перемасштабировать оси, чтобы показать все видимые данные (двойной щелчок)</translation>
    </message>
    <message>
        <source>Export image…</source>
        <translation>Экспорт изображения…</translation>
    </message>
    <message>
        <source>Export data as CSV…</source>
        <translation>Экспорт данных в CSV…</translation>
    </message>
    <message>
        <source>Copy image to clipboard</source>
        <translation>Копировать изображение в буфер обмена</translation>
    </message>
    <message>
        <source>Cannot render a %1×%2 image</source>
        <translation>Не удалось отрисовать изображение %1×%2</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Не удалось записать %1: %2</translation>
    </message>
    <message>
        <source>Created by Verstak %1</source>
        <translation>Создано в Verstak %1</translation>
    </message>
    <message>
        <source>rendering failed</source>
        <translation>ошибка отрисовки</translation>
    </message>
    <message>
        <source>Invalid PDF page size %1×%2 mm</source>
        <translation>Недопустимый размер страницы PDF: %1×%2 мм</translation>
    </message>
    <message>
        <source>Verstak %1</source>
        <translation>Verstak %1</translation>
    </message>
    <message>
        <source>Export image</source>
        <translation>Экспорт изображения</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <source>PNG image</source>
        <translation>Изображение PNG</translation>
    </message>
    <message>
        <source>SVG vector image</source>
        <translation>Векторное изображение SVG</translation>
    </message>
    <message>
        <source>PDF document</source>
        <translation>Документ PDF</translation>
    </message>
    <message>
        <source>px</source>
        <translation>пикс.</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>мм</translation>
    </message>
    <message>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <source>Pixels per inch of the PNG; 96 dpi is the size on screen</source>
        <translation>Число пикселей на дюйм в PNG; 96 dpi соответствует размеру на экране</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Файл:</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Формат:</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>Размер:</translation>
    </message>
    <message>
        <source>Resolution:</source>
        <translation>Разрешение:</translation>
    </message>
    <message>
        <source>%1 × %2 pixels</source>
        <translation>%1 × %2 пикс.</translation>
    </message>
    <message>
        <source>%1 × %2 mm</source>
        <translation>%1 × %2 мм</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG vector image (*.svg);;PDF document (*.pdf)</source>
        <translation>Изображение PNG (*.png);;Векторное изображение SVG (*.svg);;Документ PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Export data as CSV</source>
        <translation>Экспорт данных в CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Файлы CSV (*.csv)</translation>
    </message>
    <message>
        <source>Show all series</source>
        <translation>Показать все ряды</translation>
    </message>
    <message>
        <source>Show legend</source>
        <translation>Показывать легенду</translation>
    </message>
</context>
<context>
    <name>verstak::ReportWriter</name>
    <message>
        <source>Verstak %1</source>
        <translation>Verstak %1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Страница %1 из %2</translation>
    </message>
    <message>
        <source>Study parameters</source>
        <translation>Параметры исследования</translation>
    </message>
    <message>
        <source>Writing a PDF report needs a QGuiApplication (e.g. on the offscreen platform)</source>
        <translation>Для записи отчёта в PDF нужен QGuiApplication (например, на платформе offscreen)</translation>
    </message>
    <message>
        <source>Verstak report</source>
        <translation>Отчёт Verstak</translation>
    </message>
    <message>
        <source>Generated %1 by Verstak %2</source>
        <translation>Сформирован %1 в Verstak %2</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Параметр</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Значение</translation>
    </message>
    <message>
        <source>Figures in a report need a QApplication (e.g. on the offscreen platform)</source>
        <translation>Для рисунков в отчёте нужен QApplication (например, на платформе offscreen)</translation>
    </message>
    <message>
        <source>figure &apos;%1&apos;: %2</source>
        <translation>рисунок «%1»: %2</translation>
    </message>
    <message>
        <source>Figure %1.</source>
        <translation>Рисунок %1.</translation>
    </message>
    <message>
        <source>The image &quot;%1&quot; for the report is empty</source>
        <translation>Изображение «%1» для отчёта пустое</translation>
    </message>
    <message>
        <source>Table %1.</source>
        <translation>Таблица %1.</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Не удалось записать %1: %2</translation>
    </message>
    <message>
        <source>Cannot write %1: the PDF writer did not start</source>
        <translation>Не удалось записать %1: не удалось запустить запись PDF</translation>
    </message>
    <message>
        <source>Run report</source>
        <translation>Отчёт о расчёте</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Рисунки</translation>
    </message>
    <message>
        <source>3D view %1</source>
        <translation>3D-вид %1</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Результаты</translation>
    </message>
</context>
<context>
    <name>verstak::TrendView</name>
    <message>
        <source>simulated time</source>
        <translation>модельное время</translation>
    </message>
    <message>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
    <message>
        <source>low limit</source>
        <translation>нижняя граница</translation>
    </message>
    <message>
        <source>high limit</source>
        <translation>верхняя граница</translation>
    </message>
</context>
</TS>
