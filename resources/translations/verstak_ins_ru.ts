<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
<context>
    <name>InsLogEditor</name>
    <message>
        <source>Recorded logs</source>
        <translation>Записанные журналы</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>Импорт…</translation>
    </message>
    <message>
        <source>IMU format</source>
        <translation>Формат ИИБ</translation>
    </message>
    <message>
        <source>GNSS format</source>
        <translation>Формат ГНСС</translation>
    </message>
    <message>
        <source>IMU log</source>
        <translation>журнал ИИБ</translation>
    </message>
    <message>
        <source>IMU logs (*.csv);;All files (*)</source>
        <translation>Журналы ИИБ (*.csv);;Все файлы (*)</translation>
    </message>
    <message>
        <source>RTKLIB raw CSV + .tag (g, °/s, ms counter)</source>
        <translation>RTKLIB: сырой CSV + .tag (g, °/с, счётчик мс)</translation>
    </message>
    <message>
        <source>RTKLIB _sf.csv (GPST, g, rad/s)</source>
        <translation>RTKLIB _sf.csv (GPST, g, рад/с)</translation>
    </message>
    <message>
        <source>Plain CSV (t_s, gyro rad/s, accel m/s²)</source>
        <translation>Простой CSV (t_s, гироскопы рад/с, акселерометры м/с²)</translation>
    </message>
    <message>
        <source>GNSS solution</source>
        <translation>решение ГНСС</translation>
    </message>
    <message>
        <source>GNSS solutions (*.pos *.csv);;All files (*)</source>
        <translation>Решения ГНСС (*.pos *.csv);;Все файлы (*)</translation>
    </message>
    <message>
        <source>RTKLIB .pos</source>
        <translation>RTKLIB .pos</translation>
    </message>
    <message>
        <source>Plain CSV (t_s, lat, lon, h, v NED)</source>
        <translation>Простой CSV (t_s, широта, долгота, h, скорость NED)</translation>
    </message>
    <message>
        <source>Alignment</source>
        <translation>Начальная выставка</translation>
    </message>
    <message>
        <source>At rest for</source>
        <translation>Неподвижно в течение</translation>
    </message>
    <message>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <source>From the GNSS velocity once moving</source>
        <translation>По скорости ГНСС в начале движения</translation>
    </message>
    <message>
        <source>Given</source>
        <translation>Задан</translation>
    </message>
    <message>
        <source>Gyrocompassing (navigation-grade gyros)</source>
        <translation>Гирокомпасирование (навигационные гироскопы)</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>Курс</translation>
    </message>
    <message>
        <source>Given heading</source>
        <translation>Заданный курс</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Heading fit over</source>
        <translation>Курс подбирается за</translation>
    </message>
    <message>
        <source>Loosely coupled filter (INS − GNSS position and velocity)</source>
        <translation>Слабосвязанный фильтр (ИНС − ГНСС по положению и скорости)</translation>
    </message>
    <message>
        <source>Accel. VRW</source>
        <translation>Случайное блуждание скорости</translation>
    </message>
    <message>
        <source> m/s/√h</source>
        <translation> м/с/√ч</translation>
    </message>
    <message>
        <source>Gyro ARW</source>
        <translation>Случайное блуждание угла</translation>
    </message>
    <message>
        <source> °/√h</source>
        <translation> °/√ч</translation>
    </message>
    <message>
        <source>Accel. bias 1σ</source>
        <translation>Смещение акселерометров 1σ</translation>
    </message>
    <message>
        <source> mg</source>
        <translation> мg</translation>
    </message>
    <message>
        <source>Gyro bias 1σ</source>
        <translation>Смещение гироскопов 1σ</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/с</translation>
    </message>
    <message>
        <source>Initial heading 1σ</source>
        <translation>Начальный курс 1σ</translation>
    </message>
    <message>
        <source>GNSS position σ at least</source>
        <translation>σ положения ГНСС не менее</translation>
    </message>
    <message>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <source>GNSS velocity σ at least</source>
        <translation>σ скорости ГНСС не менее</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> м/с</translation>
    </message>
    <message>
        <source>Estimators</source>
        <translation>Фильтры</translation>
    </message>
    <message>
        <source>KF — open loop, the INS runs free</source>
        <translation>ФК — разомкнутая схема, ИНС работает автономно</translation>
    </message>
    <message>
        <source>AKF — open loop, adaptive</source>
        <translation>АФК — разомкнутая схема, адаптивный</translation>
    </message>
    <message>
        <source>NKF — closed loop, the errors fed back</source>
        <translation>НФК — замкнутая схема, ошибки возвращаются в решение</translation>
    </message>
    <message>
        <source>NAKF — closed loop, adaptive</source>
        <translation>НАФК — замкнутая схема, адаптивный</translation>
    </message>
    <message>
        <source>Choose estimators</source>
        <translation>Выбор фильтров</translation>
    </message>
    <message>
        <source>Innovation window</source>
        <translation>Окно невязок</translation>
    </message>
    <message>
        <source> updates</source>
        <translation> коррекций</translation>
    </message>
    <message>
        <source>GNSS outages cut out of the log</source>
        <translation>Перерывы ГНСС, вырезаемые из журнала</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Начало</translation>
    </message>
    <message>
        <source>Lengths in seconds, separated by commas; each is a separate run</source>
        <translation>Длительности в секундах через запятую; каждая — отдельный прогон</translation>
    </message>
    <message>
        <source>Lengths, s</source>
        <translation>Длительности, с</translation>
    </message>
    <message>
        <source>Change the outages</source>
        <translation>Изменить перерывы</translation>
    </message>
    <message>
        <source>Change a choice</source>
        <translation>Изменить выбор</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>Изменить: %1</translation>
    </message>
    <message>
        <source>IMU: %1 samples, %2 Hz, %3 s</source>
        <translation>ИИБ: %1 отсчётов, %2 Гц, %3 с</translation>
    </message>
    <message>
        <source>Import the IMU log</source>
        <translation>Импорт журнала ИИБ</translation>
    </message>
    <message>
        <source>GNSS: %1 fixes over %2 s</source>
        <translation>ГНСС: %1 отметок за %2 с</translation>
    </message>
    <message>
        <source>Import the GNSS solution</source>
        <translation>Импорт решения ГНСС</translation>
    </message>
</context>
<context>
    <name>InsWorkspace</name>
    <message>
        <source>Change %1</source>
        <translation>Изменить: %1</translation>
    </message>
    <message>
        <source>Edit a table</source>
        <translation>Правка таблицы</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>Add a row</source>
        <translation>Добавить строку</translation>
    </message>
    <message>
        <source>Remove a row</source>
        <translation>Удалить строку</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Сценарий</translation>
    </message>
    <message>
        <source>One horizontal channel (δV, Φ, ε, B)</source>
        <translation>Один горизонтальный канал (δV, Φ, ε, B)</translation>
    </message>
    <message>
        <source>Platform, 8 states (δV_E, δV_N, Φ_E, Φ_N, Φ_H, ε)</source>
        <translation>Платформенная, 8 состояний (δV_E, δV_N, Φ_E, Φ_N, Φ_H, ε)</translation>
    </message>
    <message>
        <source>Error model</source>
        <translation>Модель погрешностей</translation>
    </message>
    <message>
        <source>Nonlinear (RK4 + sensor noise)</source>
        <translation>Нелинейная (РК4 + шумы датчиков)</translation>
    </message>
    <message>
        <source>Linear Gaussian (what a KF assumes)</source>
        <translation>Линейная гауссова (как в ФК)</translation>
    </message>
    <message>
        <source>True errors</source>
        <translation>Истинные погрешности</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Длительность</translation>
    </message>
    <message>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Шаг</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Зерно ГСЧ</translation>
    </message>
    <message>
        <source>Monte Carlo runs</source>
        <translation>Прогонов Монте-Карло</translation>
    </message>
    <message>
        <source>Stored series</source>
        <translation>Запись рядов</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Гц</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Траектория</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>Широта</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Скорость</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> м/с</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>Курс</translation>
    </message>
    <message>
        <source>duration, s</source>
        <translation>длительность, с</translation>
    </message>
    <message>
        <source>accel., m/s²</source>
        <translation>ускор., м/с²</translation>
    </message>
    <message>
        <source>turn, °/s</source>
        <translation>разворот, °/с</translation>
    </message>
    <message>
        <source>Add segment</source>
        <translation>Добавить участок</translation>
    </message>
    <message>
        <source>Segments of constant along-track acceleration and turn rate; after the last one the motion goes on uniformly</source>
        <translation>Участки с постоянным продольным ускорением и угловой скоростью разворота; после последнего движение равномерное</translation>
    </message>
    <message>
        <source>Euler, Φ = I + F·T (the article&apos;s (11))</source>
        <translation>Эйлер, Φ = I + F·T ((11) статьи)</translation>
    </message>
    <message>
        <source>Exact, e^(F·T) and Van Loan</source>
        <translation>Точная, e^(F·T) и Ван Лоун</translation>
    </message>
    <message>
        <source>Discretisation</source>
        <translation>Дискретизация</translation>
    </message>
    <message>
        <source>Accel. bias 1σ</source>
        <translation>Смещение нуля акселерометра 1σ</translation>
    </message>
    <message>
        <source>Accel. bias</source>
        <translation>Смещение нуля акселерометра</translation>
    </message>
    <message>
        <source> mg</source>
        <translation> мg</translation>
    </message>
    <message>
        <source>Accel. VRW</source>
        <translation>Случайное блуждание скорости</translation>
    </message>
    <message>
        <source> m/s/√h</source>
        <translation> м/с/√ч</translation>
    </message>
    <message>
        <source>Gyro bias 1σ</source>
        <translation>Дрейф гироскопа 1σ</translation>
    </message>
    <message>
        <source>Gyro bias</source>
        <translation>Дрейф гироскопа</translation>
    </message>
    <message>
        <source> °/h</source>
        <translation> °/ч</translation>
    </message>
    <message>
        <source>Gyro ARW</source>
        <translation>Случайное блуждание угла</translation>
    </message>
    <message>
        <source> °/√h</source>
        <translation> °/√ч</translation>
    </message>
    <message>
        <source>Markov drift σ</source>
        <translation>Марковский дрейф σ</translation>
    </message>
    <message>
        <source>Markov drift τ</source>
        <translation>Марковский дрейф τ</translation>
    </message>
    <message>
        <source>Initial σ of δV</source>
        <translation>Начальная σ δV</translation>
    </message>
    <message>
        <source>Initial σ of tilt</source>
        <translation>Начальная σ наклона</translation>
    </message>
    <message>
        <source> ′</source>
        <translation> ′</translation>
    </message>
    <message>
        <source>Initial σ of azimuth</source>
        <translation>Начальная σ азимута</translation>
    </message>
    <message>
        <source>GNSS σ assumed</source>
        <translation>σ ГНСС в фильтре</translation>
    </message>
    <message>
        <source>Initial δV</source>
        <translation>Начальная δV</translation>
    </message>
    <message>
        <source>Initial tilt</source>
        <translation>Начальный наклон</translation>
    </message>
    <message>
        <source>Initial azimuth</source>
        <translation>Начальная ошибка азимута</translation>
    </message>
    <message>
        <source>True sensors and initial errors</source>
        <translation>Истинные датчики и начальные погрешности</translation>
    </message>
    <message>
        <source>GNSS aiding (INS − GNSS velocity)</source>
        <translation>Коррекция от ГНСС (скорость ИНС − ГНСС)</translation>
    </message>
    <message>
        <source>Period</source>
        <translation>Период</translation>
    </message>
    <message>
        <source>Velocity noise σ</source>
        <translation>Шум скорости σ</translation>
    </message>
    <message>
        <source>outage start, s</source>
        <translation>начало перерыва, с</translation>
    </message>
    <message>
        <source>end, s</source>
        <translation>конец, с</translation>
    </message>
    <message>
        <source>Add outage</source>
        <translation>Добавить перерыв</translation>
    </message>
    <message>
        <source>What the filters assume</source>
        <translation>Что предполагают фильтры</translation>
    </message>
    <message>
        <source>Estimators</source>
        <translation>Алгоритмы оценивания</translation>
    </message>
    <message>
        <source>KF</source>
        <translation>ФК</translation>
    </message>
    <message>
        <source>AKF — adaptive covariance (17)–(19)</source>
        <translation>АФК — адаптивная ковариация (17)–(19)</translation>
    </message>
    <message>
        <source>NKF — EKF on the nonlinear model</source>
        <translation>НФК — расширенный ФК на нелинейной модели</translation>
    </message>
    <message>
        <source>NAKF — adaptive NKF</source>
        <translation>НАФК — адаптивный НФК</translation>
    </message>
    <message>
        <source>GMDH-NKF — GMDH model switched in by the divergence indicator</source>
        <translation>МГУА-НФК — модель МГУА, включаемая индикатором расходимости</translation>
    </message>
    <message>
        <source>Choose estimators</source>
        <translation>Выбор алгоритмов</translation>
    </message>
    <message>
        <source>Q from the innovations (17)</source>
        <translation>Q по обновляемой последовательности (17)</translation>
    </message>
    <message>
        <source>R from the innovations</source>
        <translation>R по обновляемой последовательности</translation>
    </message>
    <message>
        <source>Adaptive filters estimate</source>
        <translation>Адаптивные фильтры оценивают</translation>
    </message>
    <message>
        <source>Innovation window (0 = all)</source>
        <translation>Окно обновлений (0 = все)</translation>
    </message>
    <message>
        <source>Indicator window</source>
        <translation>Окно индикатора</translation>
    </message>
    <message>
        <source> updates</source>
        <translation> коррекций</translation>
    </message>
    <message>
        <source>Indicator false alarm</source>
        <translation>Ложная тревога индикатора</translation>
    </message>
    <message>
        <source>GMDH sample</source>
        <translation>Выборка МГУА</translation>
    </message>
    <message>
        <source>GMDH renewal</source>
        <translation>Обновление МГУА</translation>
    </message>
    <message>
        <source>GMDH horizon</source>
        <translation>Горизонт МГУА</translation>
    </message>
    <message>
        <source>Change a choice</source>
        <translation>Изменить выбор</translation>
    </message>
    <message>
        <source>INS</source>
        <translation>ИНС</translation>
    </message>
    <message>
        <source>Simulated INS errors and GNSS aiding</source>
        <translation>Моделирование ошибок ИНС и коррекции от ГНСС</translation>
    </message>
    <message>
        <source>Recorded IMU and GNSS logs</source>
        <translation>Записанные журналы ИИБ и ГНСС</translation>
    </message>
</context>
</TS>
