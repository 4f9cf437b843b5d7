<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
<context>
    <name>LiveWorkspace</name>
    <message>
        <source>Regulation violations</source>
        <translation>Нарушения технологического регламента</translation>
    </message>
    <message>
        <source>Archive: %1</source>
        <translation>Архив: %1</translation>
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
        <source>Archive database</source>
        <translation>База данных архива</translation>
    </message>
    <message>
        <source>SQLite archive (*.sqlite)</source>
        <translation>Архив SQLite (*.sqlite)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Пауза</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Продолжить</translation>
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
    <message>
        <source>Allow &amp;large runs</source>
        <translation>Разрешить &amp;большие расчёты</translation>
    </message>
    <message>
        <source>Run studies even when their estimated memory or time exceeds the usual limits</source>
        <translation>Запускать исследования, даже если оценка памяти или времени превышает обычные пределы</translation>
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
        <source>min lot time</source>
        <translation>мин. время партии</translation>
    </message>
    <message>
        <source>min lot time, s</source>
        <translation>мин. время партии, с</translation>
    </message>
    <message>
        <source>none of the searched layouts can finish the lot</source>
        <translation>ни одна из просмотренных компоновок не может завершить партию</translation>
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
        <source>Combined scheme against feedback alone</source>
        <translation>Комбинированная схема в сравнении с одной обратной связью</translation>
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
        <source>Dock, blocks, stations and lines of sight</source>
        <translation>Док, секции, станции и визирные лучи</translation>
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
        <source>best position</source>
        <translation>лучшее положение</translation>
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
    <message>
        <source>curvature and refraction</source>
        <translation>кривизна Земли и рефракция</translation>
    </message>
    <message>
        <source>measured angles</source>
        <translation>измеренные углы</translation>
    </message>
    <message>
        <source>no redundancy</source>
        <translation>нет избыточных измерений</translation>
    </message>
    <message>
        <source>station x</source>
        <translation>станция x</translation>
    </message>
    <message>
        <source>station y</source>
        <translation>станция y</translation>
    </message>
    <message>
        <source>station z</source>
        <translation>станция z</translation>
    </message>
    <message>
        <source>suspect observation (w-test)</source>
        <translation>подозрительное измерение (w-тест)</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>не измерена</translation>
    </message>
    <message>
        <source>Deviations from the drawing (ship frame): entered pose and fitted pose</source>
        <translation>Отклонения от чертежа (система судна): при заданном и при подобранном положении</translation>
    </message>
    <message>
        <source>Hz to set, °</source>
        <translation>Hz для установки, °</translation>
    </message>
    <message>
        <source>Implausible measurements</source>
        <translation>Неправдоподобные измерения</translation>
    </message>
    <message>
        <source>Measured points (dock frame) and their intersection geometry</source>
        <translation>Измеренные точки (система дока) и геометрия засечки</translation>
    </message>
    <message>
        <source>Setting-out angles (each station in its own frame)</source>
        <translation>Углы разбивки (каждая станция в своей системе)</translation>
    </message>
    <message>
        <source>Three answers on the same data: adjustment, minimum distance, plane intersection + trigonometric heights</source>
        <translation>Три решения по одним данным: уравнивание, минимум расстояний, плановая засечка + тригонометрические высоты</translation>
    </message>
    <message>
        <source>adjusted x, m</source>
        <translation>уравненная x, м</translation>
    </message>
    <message>
        <source>adjusted y, m</source>
        <translation>уравненная y, м</translation>
    </message>
    <message>
        <source>adjusted z, m</source>
        <translation>уравненная z, м</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>угол</translation>
    </message>
    <message>
        <source>azimuth α (from north)</source>
        <translation>азимут α (от севера)</translation>
    </message>
    <message>
        <source>fitted |d|, mm</source>
        <translation>подобр. |d|, мм</translation>
    </message>
    <message>
        <source>fitted − entered</source>
        <translation>подобранное − заданное</translation>
    </message>
    <message>
        <source>height spread, mm</source>
        <translation>разброс высот, мм</translation>
    </message>
    <message>
        <source>lateral, mm</source>
        <translation>поперечное, мм</translation>
    </message>
    <message>
        <source>likely cause</source>
        <translation>вероятная причина</translation>
    </message>
    <message>
        <source>line</source>
        <translation>строка</translation>
    </message>
    <message>
        <source>min. distance − adj. x/y/z, mm</source>
        <translation>мин. расст. − уравн. x/y/z, мм</translation>
    </message>
    <message>
        <source>none of the usual mistakes explains it</source>
        <translation>ни одна из обычных ошибок этого не объясняет</translation>
    </message>
    <message>
        <source>not used (station subset)</source>
        <translation>не используется (набор станций точки)</translation>
    </message>
    <message>
        <source>plane + trig. − adj. x/y/z, mm</source>
        <translation>план + тригон. − уравн. x/y/z, мм</translation>
    </message>
    <message>
        <source>problem</source>
        <translation>проблема</translation>
    </message>
    <message>
        <source>test</source>
        <translation>тест</translation>
    </message>
    <message>
        <source>zenith z</source>
        <translation>зенитное z</translation>
    </message>
    <message>
        <source>γ plan, °</source>
        <translation>γ в плане, °</translation>
    </message>
    <message>
        <source>Data snooping: |w| of every observation (Baarda)</source>
        <translation>Поиск грубых ошибок: |w| каждого измерения (Баарда)</translation>
    </message>
    <message>
        <source>Horizontal intersection error vs intersection angle γ in plan</source>
        <translation>Горизонтальная погрешность засечки в зависимости от угла засечки γ в плане</translation>
    </message>
    <message>
        <source>a posteriori (adjustment)</source>
        <translation>апостериорные (уравнивание)</translation>
    </message>
    <message>
        <source>Amplitude spectrum of each state (its last record)</source>
        <translation>Амплитудный спектр каждого состояния (его последняя запись)</translation>
    </message>
    <message>
        <source>Analysis time and latency per record</source>
        <translation>Время анализа и задержка на запись</translation>
    </message>
    <message>
        <source>Band powers per record</source>
        <translation>Мощности в полосах по записям</translation>
    </message>
    <message>
        <source>Features per record</source>
        <translation>Признаки по записям</translation>
    </message>
    <message>
        <source>Plasma — monitoring channel of low-temperature plasma hardening</source>
        <translation>Плазма — канал контроля низкотемпературного плазменного упрочнения</translation>
    </message>
    <message>
        <source>Process state per record</source>
        <translation>Состояние процесса по записям</translation>
    </message>
    <message>
        <source>RMS in band, mA</source>
        <translation>СКЗ в полосе, мА</translation>
    </message>
    <message>
        <source>Run summary</source>
        <translation>Сводка прогона</translation>
    </message>
    <message>
        <source>Scripted state changes and their detection</source>
        <translation>Заданные смены состояния и их обнаружение</translation>
    </message>
    <message>
        <source>Spectral features per record</source>
        <translation>Спектральные признаки по записям</translation>
    </message>
    <message>
        <source>State changes (alarms)</source>
        <translation>Смены состояния (тревоги)</translation>
    </message>
    <message>
        <source>alarm</source>
        <translation>тревога</translation>
    </message>
    <message>
        <source>amplitude, mA</source>
        <translation>амплитуда, мА</translation>
    </message>
    <message>
        <source>analysis per record, mean / max</source>
        <translation>анализ записи, среднее / макс.</translation>
    </message>
    <message>
        <source>centroid, kHz</source>
        <translation>центроид, кГц</translation>
    </message>
    <message>
        <source>delay, s</source>
        <translation>задержка, с</translation>
    </message>
    <message>
        <source>detected at, s</source>
        <translation>обнаружено в, с</translation>
    </message>
    <message>
        <source>distance</source>
        <translation>расстояние</translation>
    </message>
    <message>
        <source>dropped samples</source>
        <translation>потерянные отсчёты</translation>
    </message>
    <message>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <source>from</source>
        <translation>из</translation>
    </message>
    <message>
        <source>latency per record, mean / max</source>
        <translation>задержка записи, среднее / макс.</translation>
    </message>
    <message>
        <source>mean current, mA</source>
        <translation>средний ток, мА</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>пропущено</translation>
    </message>
    <message>
        <source>nearest</source>
        <translation>ближайшее</translation>
    </message>
    <message>
        <source>power, mA²</source>
        <translation>мощность, мА²</translation>
    </message>
    <message>
        <source>sample rate</source>
        <translation>частота дискретизации</translation>
    </message>
    <message>
        <source>scripted at, s</source>
        <translation>задано в, с</translation>
    </message>
    <message>
        <source>state</source>
        <translation>состояние</translation>
    </message>
    <message>
        <source>state index</source>
        <translation>номер состояния</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <source>bytes of memory</source>
        <translation>байт памяти</translation>
    </message>
    <message>
        <source>GMDH models built (every renewal)</source>
        <translation>Модели МГУА (при каждом обновлении)</translation>
    </message>
    <message>
        <source>GMDH-NKF model</source>
        <translation>модель МГУА-НФК</translation>
    </message>
    <message>
        <source>GMDH-corrected</source>
        <translation>с коррекцией МГУА</translation>
    </message>
    <message>
        <source>GNSS outage</source>
        <translation>пропуск ГНСС</translation>
    </message>
    <message>
        <source>GNSS outages</source>
        <translation>пропуски ГНСС</translation>
    </message>
    <message>
        <source>INS study</source>
        <translation>Исследование ИНС</translation>
    </message>
    <message>
        <source>Model switches of the GMDH-NKF</source>
        <translation>Переключения моделей МГУА-НФК</translation>
    </message>
    <message>
        <source>Monte Carlo runs</source>
        <translation>Прогоны Монте-Карло</translation>
    </message>
    <message>
        <source>RMS velocity error, m/s</source>
        <translation>СКО ошибки скорости, м/с</translation>
    </message>
    <message>
        <source>Time series</source>
        <translation>Временные ряды</translation>
    </message>
    <message>
        <source>Trajectory (GNSS outages in red)</source>
        <translation>Траектория (пропуски ГНСС красным)</translation>
    </message>
    <message>
        <source>accelerometer bias B</source>
        <translation>смещение акселерометра B</translation>
    </message>
    <message>
        <source>component</source>
        <translation>компонента</translation>
    </message>
    <message>
        <source>criterion</source>
        <translation>критерий</translation>
    </message>
    <message>
        <source>divergence events</source>
        <translation>случаи расходимости</translation>
    </message>
    <message>
        <source>driftE</source>
        <translation>дрейфE</translation>
    </message>
    <message>
        <source>driftH</source>
        <translation>дрейфH</translation>
    </message>
    <message>
        <source>driftN</source>
        <translation>дрейфN</translation>
    </message>
    <message>
        <source>duration, step</source>
        <translation>длительность, шаг</translation>
    </message>
    <message>
        <source>east, km</source>
        <translation>восток, км</translation>
    </message>
    <message>
        <source>error model</source>
        <translation>модель ошибок</translation>
    </message>
    <message>
        <source>estimator / model</source>
        <translation>оценщик / модель</translation>
    </message>
    <message>
        <source>filter&apos;s gyro model</source>
        <translation>модель гироскопа в фильтре</translation>
    </message>
    <message>
        <source>gyro drift ε</source>
        <translation>дрейф гироскопа ε</translation>
    </message>
    <message>
        <source>model</source>
        <translation>модель</translation>
    </message>
    <message>
        <source>model rebuilds</source>
        <translation>перестроения модели</translation>
    </message>
    <message>
        <source>north, km</source>
        <translation>север, км</translation>
    </message>
    <message>
        <source>ns / model rebuild</source>
        <translation>нс / перестроение модели</translation>
    </message>
    <message>
        <source>ns / prediction</source>
        <translation>нс / прогноз</translation>
    </message>
    <message>
        <source>ns / update</source>
        <translation>нс / коррекция</translation>
    </message>
    <message>
        <source>platform tilt Φ</source>
        <translation>наклон платформы Φ</translation>
    </message>
    <message>
        <source>reason</source>
        <translation>причина</translation>
    </message>
    <message>
        <source>runs</source>
        <translation>прогоны</translation>
    </message>
    <message>
        <source>terms</source>
        <translation>члены</translation>
    </message>
    <message>
        <source>tiltE</source>
        <translation>наклонE</translation>
    </message>
    <message>
        <source>tiltN</source>
        <translation>наклонN</translation>
    </message>
    <message>
        <source>true accelerometer bias</source>
        <translation>истинное смещение акселерометра</translation>
    </message>
    <message>
        <source>true error</source>
        <translation>истинная ошибка</translation>
    </message>
    <message>
        <source>true gyro drift</source>
        <translation>истинный дрейф гироскопа</translation>
    </message>
    <message>
        <source>true − estimate</source>
        <translation>истина − оценка</translation>
    </message>
    <message>
        <source>velocity error δV</source>
        <translation>ошибка скорости δV</translation>
    </message>
    <message>
        <source>Event time</source>
        <translation>Время событий</translation>
    </message>
    <message>
        <source>Layout search: lower bound per layout index, lot times that beat the incumbent</source>
        <translation>Поиск компоновки: нижняя граница по индексу компоновки, времена партии, улучшившие рекорд</translation>
    </message>
    <message>
        <source>Rounded time</source>
        <translation>Округлённое время</translation>
    </message>
    <message>
        <source>Symmetries</source>
        <translation>Симметрии</translation>
    </message>
    <message>
        <source>bound for every layout (no turns, no links), s</source>
        <translation>граница для любой компоновки (без поворотов и переходов), с</translation>
    </message>
    <message>
        <source>cluster: launch orders of every layout</source>
        <translation>кластер: порядки запуска всех компоновок</translation>
    </message>
    <message>
        <source>equally near placements: the wafer launched first</source>
        <translation>при равной удалённости укладок — пластина, запущенная раньше</translation>
    </message>
    <message>
        <source>incumbent of the local search, s</source>
        <translation>рекорд локального поиска, с</translation>
    </message>
    <message>
        <source>launch orders simulated / cut</source>
        <translation>порядков запуска смоделировано / отсечено</translation>
    </message>
    <message>
        <source>layouts: symmetric / cut by bound / searched / improved / deadlocked</source>
        <translation>компоновки: симметричные / отсечены границей / перебраны / улучшили / с блокировкой</translation>
    </message>
    <message>
        <source>least bound over the searched layouts, s</source>
        <translation>наименьшая граница по перебранным компоновкам, с</translation>
    </message>
    <message>
        <source>new incumbent (lot time)</source>
        <translation>новый рекорд (время партии)</translation>
    </message>
    <message>
        <source>simulation events</source>
        <translation>событий моделирования</translation>
    </message>
    <message>
        <source>(mol/mol) per (kmol/h)</source>
        <translation>(моль/моль) на (кмоль/ч)</translation>
    </message>
    <message>
        <source>, kmol/h</source>
        <translation>, кмоль/ч</translation>
    </message>
    <message>
        <source>, mol/mol</source>
        <translation>, моль/моль</translation>
    </message>
    <message>
        <source>B, kmol/h</source>
        <translation>B, кмоль/ч</translation>
    </message>
    <message>
        <source>D, kmol/h</source>
        <translation>D, кмоль/ч</translation>
    </message>
    <message>
        <source>Design steady state (open loop start)</source>
        <translation>Расчётный стационарный режим (начало разомкнутого опыта)</translation>
    </message>
    <message>
        <source>F, kmol/h</source>
        <translation>F, кмоль/ч</translation>
    </message>
    <message>
        <source>Identification at the design point</source>
        <translation>Идентификация в расчётной точке</translation>
    </message>
    <message>
        <source>L, kmol/h</source>
        <translation>L, кмоль/ч</translation>
    </message>
    <message>
        <source>Steady-state gains, (mol/mol) per (kmol/min): ± steps | linearised (−C A⁻¹ B)</source>
        <translation>Статические коэффициенты усиления, (моль/моль) на (кмоль/мин): ± ступеньки | линеаризация (−C A⁻¹ B)</translation>
    </message>
    <message>
        <source>V, kmol/h</source>
        <translation>V, кмоль/ч</translation>
    </message>
    <message>
        <source>Xd (light key)</source>
        <translation>Xd (лёгкий ключевой)</translation>
    </message>
    <message>
        <source>Xw (light key)</source>
        <translation>Xw (лёгкий ключевой)</translation>
    </message>
    <message>
        <source>column</source>
        <translation>колонна</translation>
    </message>
    <message>
        <source>columns</source>
        <translation>колонны</translation>
    </message>
    <message>
        <source>condition number (linearised)</source>
        <translation>число обусловленности (линеаризация)</translation>
    </message>
    <message>
        <source>condition number (± steps)</source>
        <translation>число обусловленности (± ступеньки)</translation>
    </message>
    <message>
        <source>constant relative volatility</source>
        <translation>постоянная относительная летучесть</translation>
    </message>
    <message>
        <source>design</source>
        <translation>расчёт</translation>
    </message>
    <message>
        <source>experiment duration</source>
        <translation>длительность опыта</translation>
    </message>
    <message>
        <source>feed stage</source>
        <translation>тарелка питания</translation>
    </message>
    <message>
        <source>input</source>
        <translation>вход</translation>
    </message>
    <message>
        <source>label</source>
        <translation>метка</translation>
    </message>
    <message>
        <source>mode (slowest first)</source>
        <translation>мода (медленные первыми)</translation>
    </message>
    <message>
        <source>output</source>
        <translation>выход</translation>
    </message>
    <message>
        <source>relative step size</source>
        <translation>относительный размер ступеньки</translation>
    </message>
    <message>
        <source>stages</source>
        <translation>ступени</translation>
    </message>
    <message>
        <source>time constant of the L step&apos;s tail, min</source>
        <translation>постоянная времени хвоста ступеньки L, мин</translation>
    </message>
    <message>
        <source>time constant, min</source>
        <translation>постоянная времени, мин</translation>
    </message>
    <message>
        <source>time, min</source>
        <translation>время, мин</translation>
    </message>
    <message>
        <source>Δx, mol/mol</source>
        <translation>Δx, моль/моль</translation>
    </message>
    <message>
        <source>Boil-up</source>
        <translation>Паровой поток</translation>
    </message>
    <message>
        <source>Column — rectification control (ethanolamines, benchmark column A)</source>
        <translation>Колонна — управление ректификацией (этаноламины, эталонная колонна A)</translation>
    </message>
    <message>
        <source>Distillate flow D</source>
        <translation>Поток дистиллята D</translation>
    </message>
    <message>
        <source>Heating steam</source>
        <translation>Греющий пар</translation>
    </message>
    <message>
        <source>boil-up</source>
        <translation>паровой поток</translation>
    </message>
    <message>
        <source>by ± steps and the linearised model&apos;s eigenvalues</source>
        <translation>по ± ступенькам и собственным числам линеаризованной модели</translation>
    </message>
    <message>
        <source>overflow to the slop tank, kmol</source>
        <translation>перелив в сборник некондиции, кмоль</translation>
    </message>
    <message>
        <source>, truncated</source>
        <translation>, усечено</translation>
    </message>
    <message>
        <source>Axial load carried by each roller (from the screw)</source>
        <translation>Осевая нагрузка на каждый ролик (со стороны винта)</translation>
    </message>
    <message>
        <source>Axial load per thread turn of every roller at the study load</source>
        <translation>Осевая нагрузка на виток каждого ролика при расчётной нагрузке</translation>
    </message>
    <message>
        <source>Axial section in the plane of the axes: profiles and contact points</source>
        <translation>Осевое сечение в плоскости осей: профили и точки контакта</translation>
    </message>
    <message>
        <source>Axial stiffness against load</source>
        <translation>Осевая жёсткость в зависимости от нагрузки</translation>
    </message>
    <message>
        <source>Backlash (free axial play)</source>
        <translation>Люфт (свободный осевой ход)</translation>
    </message>
    <message>
        <source>Contact ellipse there (a × b)</source>
        <translation>Эллипс контакта в ней (a × b)</translation>
    </message>
    <message>
        <source>Convergence of the equilibrium at the study load</source>
        <translation>Сходимость равновесия при расчётной нагрузке</translation>
    </message>
    <message>
        <source>Engaged length</source>
        <translation>Длина зацепления</translation>
    </message>
    <message>
        <source>Equilibrium iterations, residual</source>
        <translation>Итерации равновесия, невязка</translation>
    </message>
    <message>
        <source>Force–displacement of the screw (loading and unloading)</source>
        <translation>Сила–перемещение винта (нагружение и разгрузка)</translation>
    </message>
    <message>
        <source>Kinematic lead (nut travel per screw turn)</source>
        <translation>Кинематический ход (перемещение гайки за оборот винта)</translation>
    </message>
    <message>
        <source>LM evaluations</source>
        <translation>вычисления ЛМ</translation>
    </message>
    <message>
        <source>Largest thread contact load</source>
        <translation>Наибольшая нагрузка в контакте витка</translation>
    </message>
    <message>
        <source>Lead angles screw / roller / nut</source>
        <translation>Углы подъёма винт / ролик / гайка</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Нагрузка</translation>
    </message>
    <message>
        <source>Load of every thread contact at the study load</source>
        <translation>Нагрузка каждого контакта витков при расчётной нагрузке</translation>
    </message>
    <message>
        <source>Material</source>
        <translation>Материал</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Модель</translation>
    </message>
    <message>
        <source>Monte Carlo</source>
        <translation>Монте-Карло</translation>
    </message>
    <message>
        <source>Monte Carlo samples</source>
        <translation>Выборки Монте-Карло</translation>
    </message>
    <message>
        <source>Monte Carlo: axial stiffness</source>
        <translation>Монте-Карло: осевая жёсткость</translation>
    </message>
    <message>
        <source>Monte Carlo: backlash (free axial play)</source>
        <translation>Монте-Карло: люфт (свободный осевой ход)</translation>
    </message>
    <message>
        <source>Monte Carlo: largest thread contact load</source>
        <translation>Монте-Карло: наибольшая нагрузка в контакте витка</translation>
    </message>
    <message>
        <source>Monte Carlo: load of the most loaded roller over F/n</source>
        <translation>Монте-Карло: нагрузка самого нагруженного ролика к F/n</translation>
    </message>
    <message>
        <source>Most loaded roller / (F/n)</source>
        <translation>Самый нагруженный ролик / (F/n)</translation>
    </message>
    <message>
        <source>Newton (elastic bodies)</source>
        <translation>Ньютон (упругие тела)</translation>
    </message>
    <message>
        <source>Peak contact pressure</source>
        <translation>Наибольшее контактное давление</translation>
    </message>
    <message>
        <source>Pitch</source>
        <translation>Шаг</translation>
    </message>
    <message>
        <source>Profile angle</source>
        <translation>Угол профиля</translation>
    </message>
    <message>
        <source>Rollers</source>
        <translation>Ролики</translation>
    </message>
    <message>
        <source>Screw</source>
        <translation>Винт</translation>
    </message>
    <message>
        <source>Stiffness at the given loads</source>
        <translation>Жёсткость при заданных нагрузках</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>Сводка</translation>
    </message>
    <message>
        <source>Tolerances</source>
        <translation>Допуски</translation>
    </message>
    <message>
        <source>Turns per roller and side</source>
        <translation>Витков на ролик и сторону</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Тип</translation>
    </message>
    <message>
        <source>angle about roller axis, °</source>
        <translation>угол вокруг оси ролика, °</translation>
    </message>
    <message>
        <source>angle about screw axis, °</source>
        <translation>угол вокруг оси винта, °</translation>
    </message>
    <message>
        <source>axial clearance, mm</source>
        <translation>осевой зазор, мм</translation>
    </message>
    <message>
        <source>axial load, N</source>
        <translation>осевая нагрузка, Н</translation>
    </message>
    <message>
        <source>backlash, mm</source>
        <translation>люфт, мм</translation>
    </message>
    <message>
        <source>backlash, µm</source>
        <translation>люфт, мкм</translation>
    </message>
    <message>
        <source>contact angle, °</source>
        <translation>угол контакта, °</translation>
    </message>
    <message>
        <source>contacts with the nut</source>
        <translation>контакты с гайкой</translation>
    </message>
    <message>
        <source>contacts with the screw (turned into the plane)</source>
        <translation>контакты с винтом (повёрнуты в плоскость)</translation>
    </message>
    <message>
        <source>curvatures at the contact points</source>
        <translation>кривизны в точках контакта</translation>
    </message>
    <message>
        <source>distance from the screw axis, mm</source>
        <translation>расстояние от оси винта, мм</translation>
    </message>
    <message>
        <source>ellipse a, mm</source>
        <translation>эллипс a, мм</translation>
    </message>
    <message>
        <source>ellipse b, mm</source>
        <translation>эллипс b, мм</translation>
    </message>
    <message>
        <source>equal share F/n</source>
        <translation>равная доля F/n</translation>
    </message>
    <message>
        <source>free play (backlash)</source>
        <translation>свободный ход (люфт)</translation>
    </message>
    <message>
        <source>helix tilt, °</source>
        <translation>наклон винтовой линии, °</translation>
    </message>
    <message>
        <source>largest force residual, N</source>
        <translation>наибольшая невязка сил, Н</translation>
    </message>
    <message>
        <source>load per roller</source>
        <translation>нагрузка на ролик</translation>
    </message>
    <message>
        <source>load share</source>
        <translation>доля нагрузки</translation>
    </message>
    <message>
        <source>load, N</source>
        <translation>нагрузка, Н</translation>
    </message>
    <message>
        <source>loading towards +x</source>
        <translation>нагружение в сторону +x</translation>
    </message>
    <message>
        <source>loading towards −x</source>
        <translation>нагружение в сторону −x</translation>
    </message>
    <message>
        <source>lost motion, mm</source>
        <translation>мёртвый ход, мм</translation>
    </message>
    <message>
        <source>normal clearance, mm</source>
        <translation>нормальный зазор, мм</translation>
    </message>
    <message>
        <source>normal load, N</source>
        <translation>нормальная нагрузка, Н</translation>
    </message>
    <message>
        <source>nut–roller</source>
        <translation>гайка–ролик</translation>
    </message>
    <message>
        <source>peak pressure, MPa</source>
        <translation>наибольшее давление, МПа</translation>
    </message>
    <message>
        <source>peak thread load, N</source>
        <translation>наибольшая нагрузка на виток, Н</translation>
    </message>
    <message>
        <source>radius on part, mm</source>
        <translation>радиус на детали, мм</translation>
    </message>
    <message>
        <source>radius on roller, mm</source>
        <translation>радиус на ролике, мм</translation>
    </message>
    <message>
        <source>roller flank</source>
        <translation>боковая сторона ролика</translation>
    </message>
    <message>
        <source>roller share</source>
        <translation>доля ролика</translation>
    </message>
    <message>
        <source>screw displacement, µm</source>
        <translation>перемещение винта, мкм</translation>
    </message>
    <message>
        <source>screw position root (rigid bodies)</source>
        <translation>корень для положения винта (жёсткие тела)</translation>
    </message>
    <message>
        <source>screw–roller</source>
        <translation>винт–ролик</translation>
    </message>
    <message>
        <source>stiffness, N/mm</source>
        <translation>жёсткость, Н/мм</translation>
    </message>
    <message>
        <source>stiffness, N/µm</source>
        <translation>жёсткость, Н/мкм</translation>
    </message>
    <message>
        <source>tangent dF/dX</source>
        <translation>касательная dF/dX</translation>
    </message>
    <message>
        <source>thread turn from the loaded end</source>
        <translation>виток от нагруженного конца</translation>
    </message>
    <message>
        <source>unloading from +x</source>
        <translation>разгрузка от +x</translation>
    </message>
    <message>
        <source>unloading from −x</source>
        <translation>разгрузка от −x</translation>
    </message>
    <message>
        <source>z (off the axes plane), mm</source>
        <translation>z (от плоскости осей), мм</translation>
    </message>
    <message>
        <source>PPF / measured P</source>
        <translation>PPF / измеренная P</translation>
    </message>
    <message>
        <source>PPF efficacy</source>
        <translation>Фотосинтетическая эффективность (PPF/P)</translation>
    </message>
    <message>
        <source>PPF efficacy, µmol/J</source>
        <translation>Эффективность PPF, мкмоль/Дж</translation>
    </message>
    <message>
        <source>PPF, µmol/s</source>
        <translation>PPF, мкмоль/с</translation>
    </message>
    <message>
        <source>PPFD per klx</source>
        <translation>PPFD на 1 клк</translation>
    </message>
    <message>
        <source>PPFD per klx, µmol m⁻² s⁻¹</source>
        <translation>PPFD на 1 клк, мкмоль·м⁻²·с⁻¹</translation>
    </message>
    <message>
        <source>Spectral radiant flux of the lamps with an absolute spectrum</source>
        <translation>Спектральный поток излучения ламп с абсолютным спектром</translation>
    </message>
    <message>
        <source>photon flux, µmol s⁻¹ nm⁻¹</source>
        <translation>поток фотонов, мкмоль·с⁻¹·нм⁻¹</translation>
    </message>
    <message>
        <source>Photosynthetic photon quantities (PPF: the photon flux of the PAR range)</source>
        <translation>Фотосинтетические фотонные величины (PPF — поток фотонов в диапазоне ФАР)</translation>
    </message>
    <message>
        <source>Spectral photon flux of the lamps with an absolute spectrum</source>
        <translation>Спектральный поток фотонов ламп с абсолютным спектром</translation>
    </message>
    <message>
        <source>, adaptive</source>
        <translation>, адаптивный</translation>
    </message>
    <message>
        <source>Aided solutions</source>
        <translation>Решения с коррекцией</translation>
    </message>
    <message>
        <source>Aided throughout: distance from the GNSS fix before each update, and the cost</source>
        <translation>С коррекцией на всём участке: расстояние до отметки ГНСС перед каждой коррекцией и затраты</translation>
    </message>
    <message>
        <source>GNSS cut out (longest outage)</source>
        <translation>ГНСС вырезана (самый длинный перерыв)</translation>
    </message>
    <message>
        <source>GNSS fixes</source>
        <translation>отметки ГНСС</translation>
    </message>
    <message>
        <source>GNSS solution</source>
        <translation>решение ГНСС</translation>
    </message>
    <message>
        <source>Heading (aided, unwrapped)</source>
        <translation>Курс (с коррекцией, без скачков через ±180°)</translation>
    </message>
    <message>
        <source>IMU log</source>
        <translation>журнал ИИБ</translation>
    </message>
    <message>
        <source>INS on a recorded log</source>
        <translation>ИНС по записанному журналу</translation>
    </message>
    <message>
        <source>KF/AKF open loop, NKF/NAKF closed loop (errors fed back)</source>
        <translation>ФК/АФК — разомкнутая схема, НФК/НАФК — замкнутая (ошибки возвращаются в решение)</translation>
    </message>
    <message>
        <source>Position and velocity error against GNSS during the outages</source>
        <translation>Ошибки положения и скорости относительно ГНСС во время перерывов</translation>
    </message>
    <message>
        <source>RMS distance, m</source>
        <translation>СКО расстояния, м</translation>
    </message>
    <message>
        <source>RMS position, m</source>
        <translation>СКО положения, м</translation>
    </message>
    <message>
        <source>RMS velocity, m/s</source>
        <translation>СКО скорости, м/с</translation>
    </message>
    <message>
        <source>east, m</source>
        <translation>восток, м</translation>
    </message>
    <message>
        <source>error, m</source>
        <translation>ошибка, м</translation>
    </message>
    <message>
        <source>heading, °</source>
        <translation>курс, °</translation>
    </message>
    <message>
        <source>innovation, m</source>
        <translation>невязка, м</translation>
    </message>
    <message>
        <source>max distance, m</source>
        <translation>макс. расстояние, м</translation>
    </message>
    <message>
        <source>max position, m</source>
        <translation>макс. ошибка положения, м</translation>
    </message>
    <message>
        <source>max velocity, m/s</source>
        <translation>макс. ошибка скорости, м/с</translation>
    </message>
    <message>
        <source>north, m</source>
        <translation>север, м</translation>
    </message>
    <message>
        <source>ns / mechanisation step</source>
        <translation>нс / шаг алгоритма БИНС</translation>
    </message>
    <message>
        <source>outage, s</source>
        <translation>перерыв, с</translation>
    </message>
    <message>
        <source>position at the end, m</source>
        <translation>ошибка положения в конце, м</translation>
    </message>
    <message>
        <source>Density increment against the heating rate</source>
        <translation>Приращение плотности в зависимости от скорости нагрева</translation>
    </message>
    <message>
        <source>Density increment against the maximum temperature</source>
        <translation>Приращение плотности в зависимости от максимальной температуры</translation>
    </message>
    <message>
        <source>Distribution laws fitted (maximum likelihood, best AIC first) with the Kolmogorov–Smirnov test</source>
        <translation>Подобранные законы распределения (максимальное правдоподобие, лучший по AIC первым) с критерием Колмогорова–Смирнова</translation>
    </message>
    <message>
        <source>Distribution of the accumulated pulsations and its best fit</source>
        <translation>Распределение накопленных пульсаций и лучший подобранный закон</translation>
    </message>
    <message>
        <source>Distribution of the maximum diameter and its best fit</source>
        <translation>Распределение максимального диаметра и лучший подобранный закон</translation>
    </message>
    <message>
        <source>Heating rate achieved against the target</source>
        <translation>Достигнутая скорость нагрева в зависимости от заданной</translation>
    </message>
    <message>
        <source>Heating rate held by the supervisory loop (targets dashed)</source>
        <translation>Скорость нагрева, поддерживаемая контуром управления (заданные — штрихом)</translation>
    </message>
    <message>
        <source>Maximum and minimum diameter of the plasma cloud</source>
        <translation>Максимальный и минимальный диаметр плазменного облака</translation>
    </message>
    <message>
        <source>Mode of the diameter and range of the pulsations against the heating rate</source>
        <translation>Мода диаметра и размах пульсаций в зависимости от скорости нагрева</translation>
    </message>
    <message>
        <source>Mode of the diameter and range of the pulsations against the maximum temperature</source>
        <translation>Мода диаметра и размах пульсаций в зависимости от максимальной температуры</translation>
    </message>
    <message>
        <source>Power supply set by the supervisor (ceiling dashed)</source>
        <translation>Мощность источника питания, заданная контуром (верхний предел — штрихом)</translation>
    </message>
    <message>
        <source>Pulsations of the cloud accumulated over each second</source>
        <translation>Пульсации облака, накопленные за каждую секунду</translation>
    </message>
    <message>
        <source>Relations across the trials (least squares)</source>
        <translation>Зависимости по опытам (метод наименьших квадратов)</translation>
    </message>
    <message>
        <source>Simulated cloud diameters per frame</source>
        <translation>Смоделированные диаметры облака по кадрам</translation>
    </message>
    <message>
        <source>Simulated thermocouple readings</source>
        <translation>Смоделированные показания термопары</translation>
    </message>
    <message>
        <source>Spectrum of the optical signal (maximum diameter)</source>
        <translation>Спектр оптического сигнала (максимальный диаметр)</translation>
    </message>
    <message>
        <source>Supervisory loop: heating rate against hardness gained and time in unwanted states</source>
        <translation>Контур управления: скорость нагрева, полученное упрочнение и время в нежелательных состояниях</translation>
    </message>
    <message>
        <source>Temperature and optical channels per trial</source>
        <translation>Температурный и оптический каналы по опытам</translation>
    </message>
    <message>
        <source>Temperature of the holder and the heating-rate fit</source>
        <translation>Температура держателя и аппроксимация скорости нагрева</translation>
    </message>
    <message>
        <source>Temperature of the holder in the closed loop</source>
        <translation>Температура держателя в замкнутом контуре</translation>
    </message>
    <message>
        <source>Trade-off: density increment gained against the target heating rate</source>
        <translation>Компромисс: полученное приращение плотности в зависимости от заданной скорости нагрева</translation>
    </message>
    <message>
        <source>Trade-off: time in unwanted states against the target heating rate</source>
        <translation>Компромисс: время в нежелательных состояниях в зависимости от заданной скорости нагрева</translation>
    </message>
    <message>
        <source>accumulated pulsation, mm</source>
        <translation>накопленная пульсация, мм</translation>
    </message>
    <message>
        <source>accumulated pulsations</source>
        <translation>накопленные пульсации</translation>
    </message>
    <message>
        <source>amplitude, mm</source>
        <translation>амплитуда, мм</translation>
    </message>
    <message>
        <source>diameter law</source>
        <translation>закон для диаметра</translation>
    </message>
    <message>
        <source>diameter, mm</source>
        <translation>диаметр, мм</translation>
    </message>
    <message>
        <source>heating rate, °C/s</source>
        <translation>скорость нагрева, °C/с</translation>
    </message>
    <message>
        <source>intercept</source>
        <translation>свободный член</translation>
    </message>
    <message>
        <source>mean power</source>
        <translation>средняя мощность</translation>
    </message>
    <message>
        <source>parameter a</source>
        <translation>параметр a</translation>
    </message>
    <message>
        <source>parameter b</source>
        <translation>параметр b</translation>
    </message>
    <message>
        <source>points</source>
        <translation>точек</translation>
    </message>
    <message>
        <source>power scale</source>
        <translation>масштаб мощности</translation>
    </message>
    <message>
        <source>pulsation law</source>
        <translation>закон для пульсаций</translation>
    </message>
    <message>
        <source>relation</source>
        <translation>зависимость</translation>
    </message>
    <message>
        <source>slope</source>
        <translation>наклон</translation>
    </message>
    <message>
        <source>steady error, °C/s</source>
        <translation>установившаяся ошибка, °C/с</translation>
    </message>
    <message>
        <source>supervisory loop</source>
        <translation>контур управления</translation>
    </message>
    <message>
        <source>target heating rate, °C/s</source>
        <translation>заданная скорость нагрева, °C/с</translation>
    </message>
    <message>
        <source>target, °C/s</source>
        <translation>задано, °C/с</translation>
    </message>
    <message>
        <source>temperature, °C</source>
        <translation>температура, °C</translation>
    </message>
    <message>
        <source>simulated run</source>
        <translation>смоделированный прогон</translation>
    </message>
    <message>
        <source>this run (simulated)</source>
        <translation>этот прогон (модель)</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Verstak engineering workbench</source>
        <translation>Инженерный верстак Verstak</translation>
    </message>
    <message>
        <source>Study files to open.</source>
        <translation>Файлы исследований для открытия.</translation>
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
    <name>verstak::AlarmList</name>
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
        <source>acknowledged</source>
        <translation>квитировано</translation>
    </message>
    <message>
        <source>UNACKNOWLEDGED</source>
        <translation>НЕ КВИТИРОВАНО</translation>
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
        <source>Export bars as CSV</source>
        <translation>Экспорт полос в CSV</translation>
    </message>
</context>
<context>
    <name>verstak::HeatMapView</name>
    <message>
        <source>%1 %2, %3 %4: %5 %6</source>
        <translation>%1 %2, %3 %4: %5 %6</translation>
    </message>
    <message>
        <source>no value</source>
        <translation>нет значения</translation>
    </message>
    <message>
        <source>Export image…</source>
        <translation>Экспорт изображения…</translation>
    </message>
    <message>
        <source>Export values as CSV…</source>
        <translation>Экспорт значений в CSV…</translation>
    </message>
    <message>
        <source>Export values as CSV</source>
        <translation>Экспорт значений в CSV</translation>
    </message>
</context>
<context>
    <name>verstak::HistorianJournals</name>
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
        <source>Tag</source>
        <translation>Позиция</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Граница</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Старт</translation>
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
        <source>Limit</source>
        <translation>Предел</translation>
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
    <message>
        <source>Table %1 (continued, part %2 of %3).</source>
        <translation>Таблица %1 (продолжение, часть %2 из %3).</translation>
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
