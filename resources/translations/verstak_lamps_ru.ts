<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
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
    <message>
        <source>Selected lamp — measured data</source>
        <translation>Выбранная лампа — измеренные данные</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>не измерено</translation>
    </message>
    <message>
        <source>Active electrical power P drawn by the lamp (with its ballast), W</source>
        <translation>Активная электрическая мощность P, потребляемая лампой (с пускорегулирующим аппаратом), Вт</translation>
    </message>
    <message>
        <source>Supply voltage U, V (RMS)</source>
        <translation>Напряжение питания U, В (действующее)</translation>
    </message>
    <message>
        <source>Supply current I, A (RMS)</source>
        <translation>Ток питания I, А (действующий)</translation>
    </message>
    <message>
        <source>Power P, W</source>
        <translation>Мощность P, Вт</translation>
    </message>
    <message>
        <source>Voltage U, V</source>
        <translation>Напряжение U, В</translation>
    </message>
    <message>
        <source>Current I, A</source>
        <translation>Ток I, А</translation>
    </message>
    <message>
        <source>Power factor</source>
        <translation>Коэффициент мощности</translation>
    </message>
    <message>
        <source>as given (relative or W/nm)</source>
        <translation>как задан (относительный или Вт/нм)</translation>
    </message>
    <message>
        <source>to a measured luminous flux, lm</source>
        <translation>по измеренному световому потоку, лм</translation>
    </message>
    <message>
        <source>to a measured radiant flux, W</source>
        <translation>по измеренному потоку излучения, Вт</translation>
    </message>
    <message>
        <source>A relative spectrum becomes absolute (W/nm) when scaled to the flux a sphere or goniophotometer measured: then PPF, µmol/J and luminous flux are known</source>
        <translation>Относительный спектр становится абсолютным (Вт/нм), если его масштабировать по потоку, измеренному фотометрическим шаром или гониофотометром: тогда известны PPF, мкмоль/Дж и световой поток</translation>
    </message>
    <message>
        <source>measured flux</source>
        <translation>измеренный поток</translation>
    </message>
    <message>
        <source>The measured luminous (lm) or radiant (W) flux</source>
        <translation>Измеренный световой (лм) или энергетический (Вт) поток</translation>
    </message>
    <message>
        <source>Scale spectrum</source>
        <translation>Масштаб спектра</translation>
    </message>
    <message>
        <source>Measured flux</source>
        <translation>Измеренный поток</translation>
    </message>
    <message>
        <source>Spectrum file import</source>
        <translation>Импорт файла спектра</translation>
    </message>
    <message>
        <source>The column holding the values (the wavelengths are column 0)</source>
        <translation>Столбец со значениями (длины волн — столбец 0)</translation>
    </message>
    <message>
        <source>nm</source>
        <translation>нм</translation>
    </message>
    <message>
        <source>µm</source>
        <translation>мкм</translation>
    </message>
    <message>
        <source>from the file&apos;s header (W/nm, mW/nm … or relative)</source>
        <translation>по заголовку файла (Вт/нм, мВт/нм … или относительные)</translation>
    </message>
    <message>
        <source>relative</source>
        <translation>относительные</translation>
    </message>
    <message>
        <source>W/nm</source>
        <translation>Вт/нм</translation>
    </message>
    <message>
        <source>Value column</source>
        <translation>Столбец значений</translation>
    </message>
    <message>
        <source>Wavelengths in</source>
        <translation>Длины волн в</translation>
    </message>
    <message>
        <source>Values</source>
        <translation>Значения</translation>
    </message>
    <message>
        <source>%1: “%2” is not a number</source>
        <translation>%1: «%2» — не число</translation>
    </message>
    <message>
        <source>Clear %1 of %2</source>
        <translation>очистка %1 у %2</translation>
    </message>
    <message>
        <source>Set %1 of %2 to %3</source>
        <translation>%1 у %2 = %3</translation>
    </message>
    <message>
        <source>Use the spectrum of %1 as given</source>
        <translation>спектр %1 как задан</translation>
    </message>
    <message>
        <source>Scale %1 to %2 %3</source>
        <translation>масштаб %1 по %2 %3</translation>
    </message>
    <message>
        <source>lm</source>
        <translation>лм</translation>
    </message>
    <message>
        <source>W</source>
        <translation>Вт</translation>
    </message>
    <message>
        <source>Import option %1 of %2</source>
        <translation>параметр импорта %1 у %2</translation>
    </message>
    <message>
        <source>λ = P/(U·I) = %1</source>
        <translation>λ = P/(U·I) = %1</translation>
    </message>
    <message>
        <source>needs P, U and I</source>
        <translation>нужны P, U и I</translation>
    </message>
</context>
<context>
    <name>PhotonBandShading</name>
    <message>
        <source>blue</source>
        <translation>синий</translation>
    </message>
    <message>
        <source>green</source>
        <translation>зелёный</translation>
    </message>
    <message>
        <source>red</source>
        <translation>красный</translation>
    </message>
    <message>
        <source>far-red</source>
        <translation>дальний красный</translation>
    </message>
</context>
</TS>
