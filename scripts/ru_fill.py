#!/usr/bin/env python3
"""Fill the unfinished messages of verstak_ru.ts from a source→Russian dict.

Keys are (context, source) or just source (any context). Numerus entries map to a list of
the three Russian plural forms (one / few / many)."""
import sys
import xml.etree.ElementTree as ET

ANY = {
    # ---------------- Cluster ----------------
    'Layout search': 'Поиск компоновки',
    'Search layouts': 'Искать компоновки',
    "Branch and bound over the permutations of layout_search.movable_modules (the core's search-layout command)":
        'Метод ветвей и границ по перестановкам layout_search.movable_modules (команда ядра search-layout)',
    'Not searched yet.': 'Поиск ещё не выполнялся.',
    'Add the best layout to the study': 'Добавить лучшую компоновку в исследование',
    'Layout search finished': 'Поиск компоновки завершён',
    'The layout search failed: %1': 'Поиск компоновки завершился ошибкой: %1',
    'The layout search was cancelled.': 'Поиск компоновки отменён.',
    'Layout (module positions)': 'Компоновка (расположение модулей)',
    'The layout shown in the tool picture; drag a module there onto another port to move or swap it':
        'Компоновка, показанная на схеме установки; перетащите там модуль на другой порт, чтобы переместить его или поменять местами',
    'Duplicate': 'Дублировать',
    'Clusters and robots': 'Кластеры и роботы',
    'cluster': 'кластер',
    'ports': 'порты',
    'arms': 'руки',
    'ω, rad/s': 'ω, рад/с',
    'pick, s': 'захв., с',
    'place, s': 'уклад., с',
    'rests at': 'покой',
    'Ports are equally spaced; a move takes rotation angle / ω + pick + place':
        'Порты расположены равномерно; перенос длится угол поворота / ω + захват + укладка',
    'Lot (wafers per type)': 'Партия (пластин каждого типа)',
    'Recipes (route and operation durations)': 'Рецепты (маршрут и длительности операций)',
    'type': 'тип',
    'step': 'шаг',
    'module': 'модуль',
    'duration, s': 'время, с',
    'Add operation': 'Добавить операцию',
    "Append an operation to the route of the selected row's wafer type":
        'Добавить операцию в конец маршрута типа пластин выбранной строки',
    'Remove operation': 'Удалить операцию',
    'Add wafer type': 'Добавить тип пластин',
    "A new wafer type with the route of the selected row's type":
        'Новый тип пластин с маршрутом типа выбранной строки',
    'Remove wafer type': 'Удалить тип пластин',
    'Run: all launch orders of every layout  (F5)': 'Запуск: все порядки запуска всех компоновок  (F5)',
    'waiting (blocked in a module, held on an arm)': 'ожидание (блокировка в модуле, удержание на руке)',
    'Gantt charts of layout': 'Диаграммы Ганта компоновки',
    'wheel: zoom · drag: pan · double-click: all': 'колесо: масштаб · перетаскивание: сдвиг · двойной щелчок: всё',
    'Export events CSV…': 'Экспорт событий в CSV…',
    'Press Run (F5) to search the launch orders of every layout.':
        'Нажмите «Запуск» (F5), чтобы перебрать порядки запуска всех компоновок.',
    'The Gantt charts of the best and the worst launch order appear here after a run.':
        'После расчёта здесь появятся диаграммы Ганта для лучшего и худшего порядков запуска.',
    'New cluster tool': 'Новая кластерная установка',
    # undo-stack names: lower-case nouns like the existing Lamps ones
    'Move module %1 to port %2': 'перемещение модуля %1 на порт %2',
    'Swap modules %1 and %2': 'обмен модулей %1 и %2',
    '%1 wafers of type %2': 'пластин типа %2: %1',
    'Type %1 step %2: module %3, %4 s': 'тип %1, шаг %2: модуль %3, %4 с',
    'Add an operation to type %1': 'добавление операции в тип %1',
    'Remove step %1 of type %2': 'удаление шага %1 типа %2',
    'Add wafer type %1': 'добавление типа пластин %1',
    'Remove wafer type %1': 'удаление типа пластин %1',
    '%1 (copy)': '%1 (копия)',
    'Duplicate layout %1': 'дублирование компоновки %1',
    'Remove layout %1': 'удаление компоновки %1',
    'best of the layout search (%1 s)': 'лучшая по поиску компоновки (%1 с)',
    'Add layout %1': 'добавление компоновки %1',
    'Not applied: the duration of type %1 step %2 must be a number of seconds, not “%3”.':
        'Не применено: длительность шага %2 типа %1 должна быть числом секунд, а не «%3».',
    'Not applied: %1 of cluster %2 must be %3, not “%4”.':
        'Не применено: поле «%1» кластера %2 должно быть %3, а не «%4».',
    'a whole number': 'целым числом',
    'a number': 'числом',
    'Cluster %1: %2 = %3': 'кластер %1: %2 = %3',
    'The tool cannot be drawn:\n%1': 'Установку невозможно нарисовать:\n%1',
    'The study has changed since the last run: press Run (F5) to update the results.':
        'Исследование изменилось после последнего расчёта: нажмите «Запуск» (F5), чтобы обновить результаты.',
    'ω = %1 rad/s = %2π rad/s': 'ω = %1 рад/с = %2π рад/с',
    ' wafers': ' пласт.',
    'Type %1': 'Тип %1',
    '%1 — min %2 s, max %3 s': '%1 — мин. %2 с, макс. %3 с',
    'type %1': 'тип %1',
    'lot time %1 s': 'время партии %1 с',
    'wafer %1 (type %2): %3': 'пластина %1 (тип %2): %3',
    ' at port %1': ' у порта %1',
    'Layout %1, best launch order (%2): lot time %3 s': 'Компоновка %1, лучший порядок запуска (%2): время партии %3 с',
    'Layout %1, worst launch order (%2): lot time %3 s': 'Компоновка %1, худший порядок запуска (%2): время партии %3 с',
    'The Gantt chart cannot be shown: %1': 'Диаграмму Ганта невозможно показать: %1',
    'Cannot search: %1': 'Поиск невозможен: %1',
    'Searching…': 'Поиск…',
    'Searching layouts…': 'Поиск компоновок…',
    'None of the %1 layouts can finish the lot.': 'Ни одна из компоновок (%1) не может завершить партию.',
    'Best layout: %1\nlot time %2 s with order %3; its lower bound %4 s (gap %5 %)\n%6 layouts: %7 evaluated, %8 pruned by the bound, %9 deadlocked':
        'Лучшая компоновка: %1\nвремя партии %2 с при порядке %3; нижняя граница %4 с (разрыв %5 %)\n'
        'компоновок: %6; рассчитано %7, отсечено по границе %8, с взаимной блокировкой %9',
    'Routes of the wafer types per layout (module(ring))': 'Маршруты типов пластин по компоновкам (модуль(кольцо))',
    'Gantt charts of layout %1: the best launch order above, the worst below. Rows: modules, link buffers, robot arms with their utilisation; bars: wafers by type (thin: waiting); highlighted: the bottleneck row.':
        'Диаграммы Ганта компоновки %1: сверху лучший порядок запуска, снизу худший. Строки: модули, '
        'буферы связи, руки роботов с их загрузкой; полосы: пластины по типам (тонкие — ожидание); '
        'выделена строка узкого места.',
    'Cluster': 'Кластер',
    # ---------------- Dock ----------------
    'uniform on ±limit': 'равномерное на ±пределе',
    'normal, σ = limit/3': 'нормальное, σ = предел/3',
    'How the error is spread within its passport limit (Monte Carlo and first-order σ)':
        'Как ошибка распределена в пределах паспортного допуска (Монте-Карло и σ первого порядка)',
    'Dock and pre-dock area (dock frame: x along, y across, z up)':
        'Док и придоковая зона (оси: x вдоль, y поперёк, z вверх)',
    ' m': ' м',
    'length': 'длина',
    'width': 'ширина',
    'depth': 'глубина',
    'pre-dock x from': 'зона: x от',
    'to': 'до',
    'y from': 'y от',
    'ground z': 'z земли',
    'The dock floor is at z = −depth; the pre-dock area is where stations may stand (and where the placement heat map is drawn)':
        'Дно дока на z = −глубина; в придоковой зоне могут стоять станции (там же строится тепловая карта расстановки)',
    'Ship pose: origin O1 = (a, b, c), turned ψ → ϑ → γ': 'Положение судна: O1 = (a, b, c), повороты ψ → ϑ → γ',
    ' °': ' °',
    'yaw about z': 'рыскание вокруг z',
    'pitch about y (within ±89°)': 'дифферент вокруг y (в пределах ±89°)',
    'roll about x': 'крен вокруг x',
    'Add': 'Добавить',
    # Dock passes a row kind ("station", "point"…) as %1: name the row kind in brackets
    ('DockWorkspace', 'Add %1'): 'добавление строки (%1)',
    ('DockWorkspace', 'Remove %1'): 'удаление строки (%1)',
    ('DockWorkspace', 'Edit %1'): 'правка таблицы (%1)',
    'Stations (theodolites)': 'Станции (теодолиты)',
    'geodetic network (stations on known points)': 'геодезическая сеть (станции на известных пунктах)',
    'isolated bases tied by common points': 'изолированные базы, связанные общими точками',
    'Approach': 'Схема',
    'Station positions in the dock frame, m; isolated approach: the base of each (base 0 is tied to the dock)':
        'Положения станций в системе дока, м; для изолированных баз — база каждой (база 0 привязана к доку)',
    'station': 'станция',
    'Blocks (boxes in drawing coordinates, m)': 'Блоки (габариты по чертежу, м)',
    'block': 'блок',
    'Characteristic points (drawing coordinates x1, y1, z1, m)': 'Характерные точки (по чертежу x1, y1, z1, м)',
    'block: the block the point belongs to (a new name adds a block); stations: who sights it, comma-separated (empty = every station of its base)':
        'блок: блок, которому принадлежит точка (новое имя добавляет блок); станции: кто её визирует, через запятую (пусто — все станции её базы)',
    'block 1': 'блок 1',
    'point': 'точка',
    'Common points (dock frame, m): marks both bases sight': 'Общие точки (док, м): марки, видимые с обеих баз',
    'common point': 'общая точка',
    'Instrument passport and other error limits': 'Паспорт прибора и прочие пределы ошибок',
    ' ″': ' ″',
    "δT: the theodolite's angle error limit (azimuth and elevation), arc-seconds":
        'δT: предельная ошибка угла теодолита (азимут и угол места), угловые секунды',
    'angle δT': 'угол δT',
    ' mm': ' мм',
    'Station (network point) errors Δx0, Δy0, Δz0': 'Ошибки станций (пунктов сети) Δx0, Δy0, Δz0',
    'Pose errors Δa, Δb, Δc and Δψ, Δϑ, Δγ': 'Ошибки положения Δa, Δb, Δc и Δψ, Δϑ, Δγ',
    'Drawing coordinate errors Δx1, Δy1, Δz1': 'Ошибки координат чертежа Δx1, Δy1, Δz1',
    'Measured angles': 'Измеренные углы',
    'A, °': 'A, °',
    'φ, °': 'φ, °',
    'Import CSV…': 'Импорт CSV…',
    "Columns point, station, A_deg, phi_deg separated by ',', ';' or tab (decimal comma with ';' or tab); a header line and # comments are allowed":
        'Столбцы point, station, A_deg, phi_deg через «,», «;» или табуляцию (десятичная запятая — при «;» или табуляции); допускаются строка заголовка и комментарии #',
    'Clear': 'Очистить',
    'Analysis': 'Анализ',
    'The point of the error-vs-angle and error-vs-common-points figures':
        'Точка для графиков зависимости ошибки от угла и от числа общих точек',
    'Figures for point': 'Графики для точки',
    'Placement heat map': 'Тепловая карта расстановки',
    'moving': 'при переносе',
    '   error of point': '   ошибка точки',
    '   grid': '   сетка',
    'Monte Carlo seed': 'Зерно Монте-Карло',
    'coverage probability': 'вероятность охвата',
    'at most trials': 'не более испытаний',
    'Edit dock': 'изменение дока',
    'Edit pre-dock area': 'изменение придоковой зоны',
    'Edit ship pose': 'изменение положения судна',
    'Edit δT': 'изменение δT',
    'Edit station errors': 'изменение ошибок станций',
    'Edit pose errors': 'изменение ошибок положения',
    'Edit drawing errors': 'изменение ошибок чертежа',
    'Edit coverage': 'изменение вероятности охвата',
    'Change distribution': 'смена распределения',
    'Change approach': 'смена схемы',
    'Change analysis': 'изменение анализа',
    '3D view': '3D-вид',
    'Working area': 'Рабочая зона',
    'Frame the stations and the measured points instead of the whole dock':
        'Показать станции и измеряемые точки вместо всего дока',
    'Views': 'Виды',
    ' Ellipsoids ×': ' Эллипсоиды ×',
    'The 95 % error ellipsoids are drawn this many times larger than they are':
        'Эллипсоиды ошибок 95 % рисуются во столько раз крупнее истинных',
    'Copy the table shown below (tab-separated, with its header)':
        'Скопировать таблицу ниже (через табуляцию, с заголовком)',
    'Save the table shown below as CSV': 'Сохранить таблицу ниже в CSV',
    'name': 'имя',
    'x, m': 'x, м',
    'y, m': 'y, м',
    'z, m': 'z, м',
    'base': 'база',
    'corner x1': 'угол x1',
    'y1': 'y1',
    'z1': 'z1',
    'size x1': 'разм. x1',
    'x1': 'x1',
    'stations': 'станции',
    '(heat map point or the first)': '(точка тепловой карты или первая)',
    'Ellipsoids ×%1': 'Эллипсоиды ×%1',
    'Import measured angles': 'Импорт измеренных углов',
    'Measured angles (*.csv *.tsv *.txt);;All files (*)': 'Измеренные углы (*.csv *.tsv *.txt);;Все файлы (*)',
    'Not imported: %1': 'Не импортировано: %1',
    'cannot read %1: %2': 'не удаётся прочитать %1: %2',
    '%1 has no measured angles': 'в %1 нет измеренных углов',
    'Import measured angles from %1': 'импорт измеренных углов из %1',
    'Imported %n measured angle(s) from %1.': ['Импортирован %n измеренный угол из %1.',
                                               'Импортировано %n измеренных угла из %1.',
                                               'Импортировано %n измеренных углов из %1.'],
    'Clear measured angles': 'очистка измеренных углов',
    'No measured angles: the intersections use the setting-out angles. Import a CSV file of the angles read on the instruments.':
        'Измеренных углов нет: засечки строятся по разбивочным углам. Импортируйте CSV-файл с отсчётами углов на приборах.',
    'The measured angles cannot be read until the study is valid (see below).':
        'Измеренные углы нельзя прочитать, пока исследование некорректно (см. ниже).',
    '%n measured angle(s) from %1.': ['%n измеренный угол из %1.', '%n измеренных угла из %1.',
                                      '%n измеренных углов из %1.'],
    '%n measured angle(s), kept in the study.': ['%n измеренный угол, хранится в исследовании.',
                                                 '%n измеренных угла, хранятся в исследовании.',
                                                 '%n измеренных углов, хранятся в исследовании.'],
    'Dock': 'Док',
    # ---------------- Dock point panel ----------------
    'Click a point or a station in the 3D view, or choose:': 'Щёлкните точку или станцию в 3D-виде либо выберите:',
    'Run the study to see the numbers of its points.': 'Запустите исследование, чтобы увидеть числа по его точкам.',
    'Point %1': 'Точка %1',
    'Station %1': 'Станция %1',
    'block %1': 'блок %1',
    'drawing x1, y1, z1, m': 'чертёж x1, y1, z1, м',
    'nominal x, y, z (dock), m': 'номинал x, y, z (док), м',
    'Setting-out angles': 'Разбивочные углы',
    '%1: A, φ, °': '%1: A, φ, °',
    'Intersection of the measured lines of sight': 'Засечка по измеренным визирным лучам',
    'Intersection (setting-out angles: not measured)': 'Засечка (по разбивочным углам: не измерено)',
    'x, y, z, m': 'x, y, z, м',
    'miss distance, mm': 'расхождение лучей, мм',
    'intersection angle γ, °': 'угол засечки γ, °',
    'Deviation from the drawing (ship frame)': 'Отклонение от чертежа (система судна)',
    'dx1, dy1, dz1, mm': 'dx1, dy1, dz1, мм',
    '|d|, mm': '|d|, мм',
    'Worst case of (7), all sign combinations (dock frame)': 'Наихудший случай по (7), все сочетания знаков (система дока)',
    '%1: min … max, mm': '%1: мин … макс, мм',
    'First order (dock frame)': 'Первый порядок (система дока)',
    'σ x, y, z, mm': 'σ x, y, z, мм',
    'ellipsoid semi-axes 1σ, mm': 'полуоси эллипсоида 1σ, мм',
    'Monte Carlo, JCGM 101 (dock frame)': 'Монте-Карло, JCGM 101 (система дока)',
    '%1 % interval %2, mm': 'интервал %1 % %2, мм',
    'trials': 'испытаний',
    ' (not converged)': ' (не сошлось)',
    'Setting-out angles of its points': 'Разбивочные углы её точек',
    'tie of base %1: rms residual, mm': 'привязка базы %1: СКО невязки, мм',
    'measured ties': 'измеренных связей',
    'none (no measured angles from both bases)': 'нет (нет углов, измеренных с обеих баз)',
    'Common point %1': 'Общая точка %1',
    # ---------------- widgets ----------------
    'There is no table "%1".': 'Таблицы «%1» нет.',
    '%1\n%n arm(s)': ['%1\n%n рука', '%1\n%n руки', '%1\n%n рук'],
    'Robot of %1: %2 arm(s), ω = %3 rad/s, pick %4 s, place %5 s':
        'Робот %1: рук — %2, ω = %3 рад/с, захват %4 с, укладка %5 с',
    'Port %1:%2 (free)': 'Порт %1:%2 (свободен)',
    'IN': 'ВХОД',
    'Input load lock (the whole lot, in launch order)': 'Входной шлюз загрузки (вся партия в порядке запуска)',
    'OUT': 'ВЫХОД',
    'Output load lock': 'Выходной шлюз загрузки',
    'Link buffer %1: holds one wafer, dwell %2 s': 'Буфер связи %1: вмещает одну пластину, выдержка %2 с',
    'type %1 step %2 (%3 s)': 'тип %1, шаг %2 (%3 с)',
    'Module %1 at port %2:%3 — %4. Drag it onto another port to move or swap it.':
        'Модуль %1 у порта %2:%3 — %4. Перетащите его на другой порт, чтобы переместить или поменять местами.',
    'not used by any recipe': 'не используется ни одним рецептом',
    'time, s': 'время, с',
    'waiting': 'ожидание',
    '%1 … %2 s (%3 s)': '%1 … %2 с (%3 с)',
    'bottleneck (highest utilisation)': 'узкое место (наибольшая загрузка)',
    ' — bottleneck: %1 (%2)': ' — узкое место: %1 (%2)',
    'Export bars as CSV…': 'Экспорт полос в CSV…',
    'Export bars as CSV': 'Экспорт полос в CSV',
}


def main(path):
    tree = ET.parse(path)
    filled, missing = 0, []
    for ctx in tree.getroot().iter('context'):
        cname = ctx.find('name').text
        for m in ctx.iter('message'):
            tr = m.find('translation')
            if tr.get('type') != 'unfinished':
                continue
            src = m.find('source').text
            # context-specific override first, then the shared entry, then the same-text guess
            ru = ANY.get((cname, src), ANY.get(src))
            if ru is None and tr.text and tr.text.strip() and m.get('numerus') != 'yes':
                ru = tr.text
            if ru is None:
                missing.append((cname, src))
                continue
            if m.get('numerus') == 'yes':
                assert isinstance(ru, list) and len(ru) == 3, src
                for child in list(tr):
                    tr.remove(child)
                tr.text = None
                for form in ru:
                    ET.SubElement(tr, 'numerusform').text = form
            else:
                tr.text = ru
            del tr.attrib['type']
            filled += 1
    for c, s in missing:
        print('MISSING', c, repr(s))
    ET.indent(tree, space='    ')
    with open(path, 'wb') as f:
        f.write(b'<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n')
        tree.write(f, encoding='utf-8', xml_declaration=False)
        f.write(b'\n')
    print('filled', filled)


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else 'resources/translations/verstak_ru.ts')
