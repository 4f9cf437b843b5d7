<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
<context>
    <name>AngleImportDialog</name>
    <message>
        <source>Import measured angles</source>
        <translation>Импорт измеренных углов</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <source>A: from +x towards +y (counter-clockwise)</source>
        <translation>A: от оси +x к +y (против часовой стрелки)</translation>
    </message>
    <message>
        <source>surveying azimuth α: from north (+y) clockwise</source>
        <translation>дирекционный угол (азимут) α: от севера (+y) по часовой стрелке</translation>
    </message>
    <message>
        <source>Hz: raw horizontal-circle readings (clockwise) with backsights</source>
        <translation>Hz: отсчёты по горизонтальному кругу (по часовой стрелке) с ориентированием на известные пункты</translation>
    </message>
    <message>
        <source>φ: elevation above the horizon</source>
        <translation>φ: угол наклона над горизонтом</translation>
    </message>
    <message>
        <source>z: zenith angle</source>
        <translation>z: зенитное расстояние</translation>
    </message>
    <message>
        <source>degrees (41.9476 or 41°56&apos;51.4&quot; or 41 56 51.4)</source>
        <translation>градусы (41.9476, или 41°56&apos;51.4&quot;, или 41 56 51.4)</translation>
    </message>
    <message>
        <source>gon (400 to the circle)</source>
        <translation>гоны (400 на окружность)</translation>
    </message>
    <message>
        <source>Horizontal angle</source>
        <translation>Горизонтальный угол</translation>
    </message>
    <message>
        <source>   in</source>
        <translation>   в</translation>
    </message>
    <message>
        <source>Vertical angle</source>
        <translation>Вертикальный угол</translation>
    </message>
    <message>
        <source>&lt;p&gt;Rows: &lt;b&gt;point, station, horizontal, vertical&lt;/b&gt;, separated by &apos;,&apos;, &apos;;&apos; or tab (with &apos;;&apos; or tab a decimal comma is fine); &apos;#&apos; starts a comment. The workbench&apos;s own convention is A from the +x axis towards +y and φ up from the horizon; a surveying azimuth α counts from north (+y) clockwise, so A = 90° − α, and the zenith angle z = 90° − φ. Circle readings Hz need a backsight from every station to a known point (a row whose point is another station, or a common point on the network): the station&apos;s orientation is solved in the adjustment.&lt;/p&gt;&lt;p&gt;A header line names the columns in any order and overrides the choice above: point, station, A / azimuth / hz and phi / zenith, each with _deg, _dms or _gon (e.g. &lt;tt&gt;point,station,hz_gon,zenith_gon&lt;/tt&gt;).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Строки: &lt;b&gt;точка, станция, горизонтальный, вертикальный угол&lt;/b&gt;, через &apos;,&apos;, &apos;;&apos; или табуляцию (с &apos;;&apos; или табуляцией допустима десятичная запятая); &apos;#&apos; начинает комментарий. Собственное соглашение программы: азимут A от оси +x к +y и угол наклона φ вверх от горизонта; дирекционный угол α отсчитывается от севера (+y) по часовой стрелке, поэтому A = 90° − α, а зенитное расстояние z = 90° − φ. Для отсчётов по кругу Hz с каждой станции нужно визирование на известный пункт (строка, где точка — другая станция или общая точка сети): ориентирование станции находится в уравнивании.&lt;/p&gt;&lt;p&gt;Строка заголовка называет столбцы в любом порядке и имеет приоритет над выбором выше: point, station, A / azimuth / hz и phi / zenith, каждый с _deg, _dms или _gon (например, &lt;tt&gt;point,station,hz_gon,zenith_gon&lt;/tt&gt;).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>The first lines of the file appear here.</source>
        <translation>Здесь показываются первые строки файла.</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Импортировать</translation>
    </message>
    <message>
        <source>Measured angles (*.csv *.tsv *.txt);;All files (*)</source>
        <translation>Измеренные углы (*.csv *.tsv *.txt);;Все файлы (*)</translation>
    </message>
    <message>
        <source>(cannot read %1)</source>
        <translation>(не удаётся прочитать %1)</translation>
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
        <source>Not imported: %1</source>
        <translation>Не импортировано: %1</translation>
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
        <source>Dock</source>
        <translation>Док</translation>
    </message>
    <message>
        <source>Solution</source>
        <translation>Решение</translation>
    </message>
    <message>
        <source>least-squares adjustment (angle space)</source>
        <translation>уравнивание по МНК (по углам)</translation>
    </message>
    <message>
        <source>minimum distance between the lines of sight</source>
        <translation>минимум расстояний до визирных лучей</translation>
    </message>
    <message>
        <source>plane intersection + trigonometric heights</source>
        <translation>плановая засечка + тригонометрическое нивелирование</translation>
    </message>
    <message>
        <source>The answer the deviations, the pose fit and the 3D view use; all three are computed and compared in the Solutions table</source>
        <translation>Решение, по которому считаются отклонения, подбор положения и 3D-вид; вычисляются все три и сравниваются в таблице решений</translation>
    </message>
    <message>
        <source>Points from</source>
        <translation>Точки по</translation>
    </message>
    <message>
        <source>equal</source>
        <translation>равные</translation>
    </message>
    <message>
        <source>1/d</source>
        <translation>1/d</translation>
    </message>
    <message>
        <source>1/d² (angle space to first order)</source>
        <translation>1/d² (в первом порядке как по углам)</translation>
    </message>
    <message>
        <source>Weights of the lines of sight in the minimum-distance solution, d the distance to the point</source>
        <translation>Веса визирных лучей в решении по минимуму расстояний, d — расстояние до точки</translation>
    </message>
    <message>
        <source>minimum distance weights</source>
        <translation>веса минимума расстояний</translation>
    </message>
    <message>
        <source>correct vertical angles for Earth curvature and refraction</source>
        <translation>поправки вертикальных углов за кривизну Земли и рефракцию</translation>
    </message>
    <message>
        <source>Refraction coefficient k: tan φ = (Δz − (1 − k) ρ² / 2R) / ρ, R = 6371 km</source>
        <translation>Коэффициент рефракции k: tg φ = (Δz − (1 − k) ρ² / 2R) / ρ, R = 6371 км</translation>
    </message>
    <message>
        <source>   refraction coefficient k</source>
        <translation>   коэффициент рефракции k</translation>
    </message>
    <message>
        <source>Level of the two-sided χ² test of the variance factor σ̂0²</source>
        <translation>Уровень двустороннего критерия χ² для коэффициента дисперсии σ̂0²</translation>
    </message>
    <message>
        <source>global test level α</source>
        <translation>уровень глобального теста α</translation>
    </message>
    <message>
        <source>Change solution</source>
        <translation>изменение решения</translation>
    </message>
    <message>
        <source>Likely cause: %1</source>
        <translation>Вероятная причина: %1</translation>
    </message>
    <message>
        <source>⚠ Implausible measurements — do not trust these points:
%1</source>
        <translation>⚠ Неправдоподобные измерения — этим точкам доверять нельзя:
%1</translation>
    </message>
    <message>
        <source>No adjustment: no point is measured from two stations.</source>
        <translation>Уравнивания нет: ни одна точка не измерена с двух станций.</translation>
    </message>
    <message>
        <source>Adjustment: no redundancy, nothing is checked.</source>
        <translation>Уравнивание: избыточных измерений нет, ничего не проверяется.</translation>
    </message>
    <message>
        <source>Adjustment: σ̂0² = %1 (r = %2); global test %3 at α = %4 (χ² in [%5, %6]).</source>
        <translation>Уравнивание: σ̂0² = %1 (r = %2); глобальный тест %3 при α = %4 (χ² в [%5, %6]).</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>пройден</translation>
    </message>
    <message>
        <source>FAILED</source>
        <translation>НЕ ПРОЙДЕН</translation>
    </message>
    <message>
        <source>Suspect (w-test): %1.</source>
        <translation>Подозрительное измерение (w-тест): %1.</translation>
    </message>
    <message>
        <source>No suspect observation (w-test).</source>
        <translation>Подозрительных измерений нет (w-тест).</translation>
    </message>
</context>
<context>
    <name>MeasuredAnglesBox</name>
    <message>
        <source>Measured angles</source>
        <translation>Измеренные углы</translation>
    </message>
    <message>
        <source>Import CSV…</source>
        <translation>Импорт CSV…</translation>
    </message>
    <message>
        <source>Rows point, station, horizontal, vertical separated by &apos;,&apos;, &apos;;&apos; or tab; choose how the angles are given (A or azimuth or circle readings, elevation or zenith, degrees or gon)</source>
        <translation>Строки: точка, станция, горизонтальный, вертикальный угол через &apos;,&apos;, &apos;;&apos; или табуляцию; выберите, как заданы углы (A, азимут или отсчёты по кругу; угол наклона или зенитное расстояние; градусы или гоны)</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Очистить</translation>
    </message>
    <message>
        <source>line</source>
        <translation>строка</translation>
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
        <source>horizontal, °</source>
        <translation>горизонтальный, °</translation>
    </message>
    <message>
        <source>vertical, °</source>
        <translation>вертикальный, °</translation>
    </message>
    <message>
        <source>No measured angles: the points are not measured (the error analysis is the plan). Import a CSV file of the angles read on the instruments.</source>
        <translation>Измеренных углов нет: точки не измерены (анализ ошибок — это план). Импортируйте CSV-файл с углами, снятыми с приборов.</translation>
    </message>
    <message>
        <source>The measured angles cannot be read until the study is valid (see below).</source>
        <translation>Измеренные углы нельзя прочитать, пока исследование некорректно (см. ниже).</translation>
    </message>
    <message>
        <source>A, °</source>
        <translation>A, °</translation>
    </message>
    <message>
        <source>azimuth α, °</source>
        <translation>азимут α, °</translation>
    </message>
    <message>
        <source>circle Hz, °</source>
        <translation>отсчёт Hz, °</translation>
    </message>
    <message>
        <source>φ, °</source>
        <translation>φ, °</translation>
    </message>
    <message>
        <source>zenith z, °</source>
        <translation>зенитное z, °</translation>
    </message>
    <message>
        <source>Read as A (from +x towards +y) and %1.</source>
        <translation>Прочитаны как A (от +x к +y) и %1.</translation>
    </message>
    <message>
        <source>φ (elevation)</source>
        <translation>φ (угол наклона)</translation>
    </message>
    <message>
        <source>z (zenith angle)</source>
        <translation>z (зенитное расстояние)</translation>
    </message>
    <message>
        <source>Read as surveying azimuths α (from north = +y, clockwise; A = 90° − α) and %1.</source>
        <translation>Прочитаны как азимуты α (от севера = +y по часовой стрелке; A = 90° − α) и %1.</translation>
    </message>
    <message>
        <source>Read as horizontal-circle readings Hz (A = ω − Hz, ω from the backsights) and %1.</source>
        <translation>Прочитаны как отсчёты по горизонтальному кругу Hz (A = ω − Hz, ω по ориентирным направлениям) и %1.</translation>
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
        <source>x, y, z, m</source>
        <translation>x, y, z, м</translation>
    </message>
    <message>
        <source>miss distance, mm</source>
        <translation>расхождение лучей, мм</translation>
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
    <message>
        <source>Not measured</source>
        <translation>Не измерена</translation>
    </message>
    <message>
        <source>measured lines of sight</source>
        <translation>измеренных визирных лучей</translation>
    </message>
    <message>
        <source> (2 needed)</source>
        <translation> (нужно 2)</translation>
    </message>
    <message>
        <source>intersection angle γ (plan), °</source>
        <translation>угол засечки γ (в плане), °</translation>
    </message>
    <message>
        <source>Measured point (%1)</source>
        <translation>Измеренная точка (%1)</translation>
    </message>
    <message>
        <source>minimum distance − adjustment, mm</source>
        <translation>минимум расстояний − уравнивание, мм</translation>
    </message>
    <message>
        <source>plane + trig. heights − adjustment, mm</source>
        <translation>плановая + тригоном. высоты − уравнивание, мм</translation>
    </message>
    <message>
        <source>σ a priori x, y, z, mm</source>
        <translation>σ априорная x, y, z, мм</translation>
    </message>
    <message>
        <source>σ a posteriori x, y, z, mm</source>
        <translation>σ апостериорная x, y, z, мм</translation>
    </message>
    <message>
        <source>to the fitted pose dx1, dy1, dz1, mm</source>
        <translation>к подобранному положению dx1, dy1, dz1, мм</translation>
    </message>
    <message>
        <source>to the fitted pose |d|, mm</source>
        <translation>к подобранному положению |d|, мм</translation>
    </message>
</context>
</TS>
