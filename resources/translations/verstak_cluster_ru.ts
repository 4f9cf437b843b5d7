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
    <message>
        <source>Best layout: %1
lot time %2 s with order %3; its lower bound %4 s (gap %5 %)
%6 layouts: %7 searched, %8 cut by their bound, %9 symmetric to another</source>
        <translation>Лучшая компоновка: %1
время партии %2 с при порядке %3; нижняя граница %4 с (разрыв %5 %)
компоновок: %6; перебрано %7, отсечено по границе %8, симметричных другим %9</translation>
    </message>
    <message>
        <source>Proven optimal over all layouts.</source>
        <translation>Оптимальность доказана по всем компоновкам.</translation>
    </message>
    <message>
        <source>Searched part of the layouts only.</source>
        <translation>Перебрана только часть компоновок.</translation>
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
</TS>
