<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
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
        <source>Step</source>
        <translation>Шаг</translation>
    </message>
    <message>
        <source>Advance one archive period while paused</source>
        <translation>На паузе: продвинуться на один период архива</translation>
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
        <source>Regulation violations</source>
        <translation>Нарушения технологического регламента</translation>
    </message>
    <message>
        <source>Operator decisions</source>
        <translation>Журнал действий оператора</translation>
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
    <message>
        <source>P4 terms</source>
        <translation>Термы P4</translation>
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
    <name>FuzzyTermsEditor</name>
    <message>
        <source>Membership functions. Shapes: triangle (a b c), trapezoid (a b c d), ramp (start end: 0 at start, 1 at end). Points lie in the variable&apos;s range.</source>
        <translation>Функции принадлежности. Формы: triangle — треугольник (a b c), trapezoid — трапеция (a b c d), ramp — рампа (начало конец: 0 в начале, 1 в конце). Точки лежат в диапазоне переменной.</translation>
    </message>
    <message>
        <source>Variable</source>
        <translation>Переменная</translation>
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
        <source>Term</source>
        <translation>Терм</translation>
    </message>
    <message>
        <source>Shape</source>
        <translation>Форма</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Точки</translation>
    </message>
    <message>
        <source>Add term</source>
        <translation>Добавить терм</translation>
    </message>
    <message>
        <source>Remove term</source>
        <translation>Удалить терм</translation>
    </message>
    <message>
        <source>Edit fuzzy range</source>
        <translation>Изменение диапазона нечёткой переменной</translation>
    </message>
    <message>
        <source>Edit fuzzy term</source>
        <translation>Изменение терма</translation>
    </message>
    <message>
        <source>Add fuzzy term</source>
        <translation>Добавление терма</translation>
    </message>
    <message>
        <source>Remove fuzzy term</source>
        <translation>Удаление терма</translation>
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
</TS>
