<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
<context>
    <name>PlasmaWorkspace</name>
    <message>
        <source>Live</source>
        <translation>Реальное время</translation>
    </message>
    <message>
        <source>Journals</source>
        <translation>Журналы</translation>
    </message>
    <message>
        <source>Run results</source>
        <translation>Результаты расчёта</translation>
    </message>
    <message>
        <source>Run the study (batch, F5)</source>
        <translation>Рассчитать исследование (пакетно, F5)</translation>
    </message>
    <message>
        <source>New plasma study</source>
        <translation>Новое исследование плазмы</translation>
    </message>
    <message>
        <source>Set %1</source>
        <translation>Задать: %1</translation>
    </message>
    <message>
        <source>Acquisition (simulator)</source>
        <translation>Регистрация (имитатор)</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>Частота дискретизации</translation>
    </message>
    <message>
        <source>S/s</source>
        <translation>отсч./с</translation>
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
        <source>ADC bits</source>
        <translation>Разрядность АЦП</translation>
    </message>
    <message>
        <source>bit</source>
        <translation>бит</translation>
    </message>
    <message>
        <source>ADC full scale</source>
        <translation>Шкала АЦП</translation>
    </message>
    <message>
        <source>V</source>
        <translation>В</translation>
    </message>
    <message>
        <source>Shunt</source>
        <translation>Шунт</translation>
    </message>
    <message>
        <source>Ω</source>
        <translation>Ом</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>Записи</translation>
    </message>
    <message>
        <source>Record length</source>
        <translation>Длительность записи</translation>
    </message>
    <message>
        <source>Record period</source>
        <translation>Период записи</translation>
    </message>
    <message>
        <source>Analysis</source>
        <translation>Анализ</translation>
    </message>
    <message>
        <source>Band from</source>
        <translation>Полоса от</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Гц</translation>
    </message>
    <message>
        <source>Band to</source>
        <translation>Полоса до</translation>
    </message>
    <message>
        <source>Welch segment</source>
        <translation>Сегмент Уэлча</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Окно</translation>
    </message>
    <message>
        <source>Set window</source>
        <translation>Задать окно</translation>
    </message>
    <message>
        <source>Process states of the simulator: %1. Their signatures and the schedule are edited in the study file.</source>
        <translation>Состояния процесса в имитаторе: %1. Их сигнатуры и график задаются в файле исследования.</translation>
    </message>
    <message>
        <source>Live acquisition</source>
        <translation>Регистрация в реальном времени</translation>
    </message>
    <message>
        <source>Process simulator</source>
        <translation>Имитатор процесса</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Воспроизведение записи</translation>
    </message>
    <message>
        <source>Sound-card capture</source>
        <translation>Звуковая карта</translation>
    </message>
    <message>
        <source>recording (.h5) to replay</source>
        <translation>запись (.h5) для воспроизведения</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>реальное время</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>как можно быстрее</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Пуск</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Стоп</translation>
    </message>
    <message>
        <source>Record to HDF5</source>
        <translation>Записывать в HDF5</translation>
    </message>
    <message>
        <source>next to the study, or the documents folder</source>
        <translation>рядом с исследованием или в папке документов</translation>
    </message>
    <message>
        <source>Not acquiring.</source>
        <translation>Регистрация не идёт.</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Источник</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Скорость</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>Архив</translation>
    </message>
    <message>
        <source>Stopped after %1 s, %2 records.</source>
        <translation>Остановлено через %1 с, %2 записей.</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Запись</translation>
    </message>
    <message>
        <source>HDF5 recordings (*.h5)</source>
        <translation>Записи HDF5 (*.h5)</translation>
    </message>
    <message>
        <source>Current</source>
        <translation>Ток</translation>
    </message>
    <message>
        <source>Process state</source>
        <translation>Состояние процесса</translation>
    </message>
    <message>
        <source>Band powers</source>
        <translation>Мощности полос</translation>
    </message>
    <message>
        <source>Acquisition</source>
        <translation>Регистрация</translation>
    </message>
    <message>
        <source>power, mA²</source>
        <translation>мощность, мА²</translation>
    </message>
    <message>
        <source>Features</source>
        <translation>Признаки</translation>
    </message>
    <message>
        <source>value</source>
        <translation>значение</translation>
    </message>
    <message>
        <source>State timeline</source>
        <translation>Последовательность состояний</translation>
    </message>
    <message>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
    <message>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <source>Scrub back through the records of the run; to the right end to follow the live data</source>
        <translation>Просмотр прошлых записей прогона; в крайнее правое положение — следить за текущими данными</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Запись</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>неизвестно</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Невозможно запустить: %1</translation>
    </message>
    <message>
        <source>Choose the recording to replay.</source>
        <translation>Выберите запись для воспроизведения.</translation>
    </message>
    <message>
        <source>Acquisition stopped: %1</source>
        <translation>Регистрация остановлена: %1</translation>
    </message>
    <message>
        <source>Learning the states&apos; signatures…</source>
        <translation>Обучение на сигнатурах состояний…</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Перезапуск</translation>
    </message>
    <message>
        <source>RMS in band</source>
        <translation>СКЗ в полосе</translation>
    </message>
    <message>
        <source>centroid / 10 kHz</source>
        <translation>центроид / 10 кГц</translation>
    </message>
    <message>
        <source>state</source>
        <translation>состояние</translation>
    </message>
    <message>
        <source>Acquiring.</source>
        <translation>Идёт регистрация.</translation>
    </message>
    <message>
        <source>Process state changed: %1 → %2</source>
        <translation>Состояние процесса изменилось: %1 → %2</translation>
    </message>
    <message>
        <source>alarm state</source>
        <translation>аварийное состояние</translation>
    </message>
    <message>
        <source>state change</source>
        <translation>смена состояния</translation>
    </message>
    <message>
        <source>%1 mA</source>
        <translation>%1 мА</translation>
    </message>
    <message>
        <source> mA²</source>
        <translation> мА²</translation>
    </message>
    <message>
        <source>Spectrum of the last record</source>
        <translation>Спектр последней записи</translation>
    </message>
    <message>
        <source>%1 s, %2 MS, %3 records; latency %4 ms (max %5); dropped %6; recorded %7 MS</source>
        <translation>%1 с, %2 Мотсч., %3 записей; задержка %4 мс (макс. %5); потеряно %6; записано %7 Мотсч.</translation>
    </message>
    <message>
        <source>Signal (newest samples)</source>
        <translation>Сигнал (последние отсчёты)</translation>
    </message>
    <message>
        <source>Finished: %1 s, %2 records.</source>
        <translation>Завершено: %1 с, %2 записей.</translation>
    </message>
    <message>
        <source>record</source>
        <translation>запись</translation>
    </message>
    <message>
        <source>%1 (record at %2 s)</source>
        <translation>%1 (запись на %2 с)</translation>
    </message>
    <message>
        <source>Spectrum of the record at %1 s</source>
        <translation>Спектр записи на %1 с</translation>
    </message>
    <message>
        <source>Run the study or acquire live first: the report shows their results.</source>
        <translation>Сначала рассчитайте исследование или проведите регистрацию: отчёт показывает их результаты.</translation>
    </message>
    <message>
        <source>Plasma: %1</source>
        <translation>Плазма: %1</translation>
    </message>
    <message>
        <source>Spectrum</source>
        <translation>Спектр</translation>
    </message>
    <message>
        <source>Spectrogram over the run</source>
        <translation>Спектрограмма прогона</translation>
    </message>
    <message>
        <source>State changes</source>
        <translation>Смены состояния</translation>
    </message>
    <message>
        <source>Operator decisions</source>
        <translation>Действия оператора</translation>
    </message>
    <message>
        <source>Batch run</source>
        <translation>Пакетный расчёт</translation>
    </message>
    <message>
        <source>Plasma</source>
        <translation>Плазма</translation>
    </message>
    <message>
        <source>Temperature, cloud</source>
        <translation>Температура, облако</translation>
    </message>
    <message>
        <source>The study simulates no discharge (no states and schedule): its trials and loop run with Run (F5).</source>
        <translation>Исследование не моделирует разряд (нет состояний и графика): его опыты и контур запускаются кнопкой «Запуск» (F5).</translation>
    </message>
    <message>
        <source>%1 °C, %2 mm</source>
        <translation>%1 °C, %2 мм</translation>
    </message>
    <message>
        <source>no temperature channel</source>
        <translation>нет температурного канала</translation>
    </message>
    <message>
        <source>time since start</source>
        <translation>время от начала</translation>
    </message>
</context>
<context>
    <name>SoundCardCapture</name>
    <message>
        <source>No audio capture device on this machine: the sound-card source is not available.</source>
        <translation>На этой машине нет устройства записи звука: источник «звуковая карта» недоступен.</translation>
    </message>
    <message>
        <source>Capture device: %1 (%2 Hz)</source>
        <translation>Устройство записи: %1 (%2 Гц)</translation>
    </message>
    <message>
        <source>%1 offers no integer sample format</source>
        <translation>%1 не даёт целочисленных отсчётов</translation>
    </message>
    <message>
        <source>%1 could not be opened for capture</source>
        <translation>%1 не удалось открыть для записи</translation>
    </message>
</context>
</TS>
