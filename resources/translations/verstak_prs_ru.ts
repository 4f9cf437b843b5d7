<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
<context>
    <name>PrsEditor</name>
    <message>
        <source> mm</source>
        <translation> мм</translation>
    </message>
    <message>
        <source>Mechanism</source>
        <translation>Механизм</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Тип</translation>
    </message>
    <message>
        <source>standard planetary</source>
        <translation>стандартная планетарная</translation>
    </message>
    <message>
        <source>inverted</source>
        <translation>инверсная</translation>
    </message>
    <message>
        <source>recirculating (grooved rollers)</source>
        <translation>с рециркуляцией (кольцевые канавки роликов)</translation>
    </message>
    <message>
        <source>differential (grooved rollers and nut)</source>
        <translation>дифференциальная (канавки на роликах и гайке)</translation>
    </message>
    <message>
        <source>Which lead condition the starts and hands must satisfy (README, PRS)</source>
        <translation>Какому условию ходов должны удовлетворять заходности и направления резьбы (README, PRS)</translation>
    </message>
    <message>
        <source>Pitch</source>
        <translation>Шаг</translation>
    </message>
    <message>
        <source>The same pitch on screw, rollers and nut</source>
        <translation>Один и тот же шаг у винта, роликов и гайки</translation>
    </message>
    <message>
        <source>Profile angle</source>
        <translation>Угол профиля</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Included angle 2α of the thread</source>
        <translation>Угол профиля резьбы 2α</translation>
    </message>
    <message>
        <source>Engaged length</source>
        <translation>Длина зацепления</translation>
    </message>
    <message>
        <source>Threads per roller and side: floor(length / pitch) + 1</source>
        <translation>Витков на ролик и сторону: floor(длина / шаг) + 1</translation>
    </message>
    <message>
        <source>Number of rollers</source>
        <translation>Число роликов</translation>
    </message>
    <message>
        <source>Equally spaced around the screw</source>
        <translation>Равномерно расставлены вокруг винта</translation>
    </message>
    <message>
        <source>Starts</source>
        <translation>Заходность</translation>
    </message>
    <message>
        <source>0 = annular grooves (no helix)</source>
        <translation>0 = кольцевые канавки (без винтовой линии)</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>Направление</translation>
    </message>
    <message>
        <source>right</source>
        <translation>правое</translation>
    </message>
    <message>
        <source>left</source>
        <translation>левое</translation>
    </message>
    <message>
        <source>Pitch diameter</source>
        <translation>Средний диаметр</translation>
    </message>
    <message>
        <source>Crest (minor) diameter</source>
        <translation>Диаметр вершин (внутренний)</translation>
    </message>
    <message>
        <source>Crest diameter</source>
        <translation>Диаметр вершин</translation>
    </message>
    <message>
        <source>Root (major) diameter</source>
        <translation>Диаметр впадин (наружный)</translation>
    </message>
    <message>
        <source>Root diameter</source>
        <translation>Диаметр впадин</translation>
    </message>
    <message>
        <source>Inner end of the working flank; the relieved root below is not modelled</source>
        <translation>Внутренняя граница рабочей боковой стороны; поднутрение впадины ниже не моделируется</translation>
    </message>
    <message>
        <source>Tooth thickness</source>
        <translation>Толщина витка</translation>
    </message>
    <message>
        <source>Axial, on the pitch diameter (p/2 if not set)</source>
        <translation>Осевая, на среднем диаметре (p/2, если не задана)</translation>
    </message>
    <message>
        <source>Outer diameter</source>
        <translation>Наружный диаметр</translation>
    </message>
    <message>
        <source>For the nut&apos;s axial compliance (elastic bodies)</source>
        <translation>Для осевой податливости гайки (упругие тела)</translation>
    </message>
    <message>
        <source>Flank profile</source>
        <translation>Профиль боковой стороны</translation>
    </message>
    <message>
        <source>convex arc</source>
        <translation>выпуклая дуга</translation>
    </message>
    <message>
        <source>straight</source>
        <translation>прямой</translation>
    </message>
    <message>
        <source>Arc radius</source>
        <translation>Радиус дуги</translation>
    </message>
    <message>
        <source>r / sin α puts the arc&apos;s centre on the roller axis</source>
        <translation>r / sin α помещает центр дуги на ось ролика</translation>
    </message>
    <message>
        <source>Screw</source>
        <translation>Винт</translation>
    </message>
    <message>
        <source>Nut</source>
        <translation>Гайка</translation>
    </message>
    <message>
        <source>Rollers</source>
        <translation>Ролики</translation>
    </message>
    <message>
        <source>Material</source>
        <translation>Материал</translation>
    </message>
    <message>
        <source>Young&apos;s modulus</source>
        <translation>Модуль Юнга</translation>
    </message>
    <message>
        <source> GPa</source>
        <translation> ГПа</translation>
    </message>
    <message>
        <source>Poisson&apos;s ratio</source>
        <translation>Коэффициент Пуассона</translation>
    </message>
    <message>
        <source>Load and model</source>
        <translation>Нагрузка и модель</translation>
    </message>
    <message>
        <source>Axial load</source>
        <translation>Осевая нагрузка</translation>
    </message>
    <message>
        <source> N</source>
        <translation> Н</translation>
    </message>
    <message>
        <source>Stiffness at (N)</source>
        <translation>Жёсткость при (Н)</translation>
    </message>
    <message>
        <source>Loads, comma-separated</source>
        <translation>Нагрузки через запятую</translation>
    </message>
    <message>
        <source>Curve points</source>
        <translation>Точек кривой</translation>
    </message>
    <message>
        <source>Force–displacement points per direction</source>
        <translation>Точек кривой «сила — перемещение» в каждом направлении</translation>
    </message>
    <message>
        <source>Bodies</source>
        <translation>Тела</translation>
    </message>
    <message>
        <source>rigid (Hertz only, the article)</source>
        <translation>жёсткие (только Герц, как в статье)</translation>
    </message>
    <message>
        <source>elastic cores and teeth</source>
        <translation>упругие стержни и витки</translation>
    </message>
    <message>
        <source>Curvatures</source>
        <translation>Кривизны</translation>
    </message>
    <message>
        <source>article&apos;s flank radii</source>
        <translation>радиусы боковых сторон по статье</translation>
    </message>
    <message>
        <source>at the contact points</source>
        <translation>в точках контакта</translation>
    </message>
    <message>
        <source>Nut held at</source>
        <translation>Гайка закреплена</translation>
    </message>
    <message>
        <source>the loaded end</source>
        <translation>с нагруженного торца</translation>
    </message>
    <message>
        <source>the opposite end</source>
        <translation>с противоположного торца</translation>
    </message>
    <message>
        <source>Tolerances (± half field)</source>
        <translation>Допуски (± половина поля)</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>шаг</translation>
    </message>
    <message>
        <source>diameter</source>
        <translation>диаметр</translation>
    </message>
    <message>
        <source>screw</source>
        <translation>винт</translation>
    </message>
    <message>
        <source>roller</source>
        <translation>ролик</translation>
    </message>
    <message>
        <source>nut</source>
        <translation>гайка</translation>
    </message>
    <message>
        <source>Tolerance = ± kσ, k</source>
        <translation>Допуск = ± kσ, k</translation>
    </message>
    <message>
        <source>Monte Carlo</source>
        <translation>Монте-Карло</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Выборок</translation>
    </message>
    <message>
        <source>Sets of parts drawn within the tolerances</source>
        <translation>Комплектов деталей, разыгранных в пределах допусков</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Зерно</translation>
    </message>
    <message>
        <source>The same seed gives the same result</source>
        <translation>Одно и то же зерно даёт один и тот же результат</translation>
    </message>
    <message>
        <source>Threads</source>
        <translation>Потоки</translation>
    </message>
    <message>
        <source>0 = all cores; the result does not depend on it</source>
        <translation>0 = все ядра; результат от этого не зависит</translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation>Изменение: %1</translation>
    </message>
</context>
<context>
    <name>PrsWorkspace</name>
    <message>
        <source>thread turn from the loaded end</source>
        <translation>виток от нагруженного торца</translation>
    </message>
    <message>
        <source>roller</source>
        <translation>ролик</translation>
    </message>
    <message>
        <source>N</source>
        <translation>Н</translation>
    </message>
    <message>
        <source>No section</source>
        <translation>Без сечения</translation>
    </message>
    <message>
        <source>Nut cut open</source>
        <translation>Гайка с вырезом</translation>
    </message>
    <message>
        <source>Section in the plane of the axes</source>
        <translation>Сечение плоскостью осей</translation>
    </message>
    <message>
        <source>Section planes cut the thread surfaces to show the contacts inside</source>
        <translation>Секущие плоскости разрезают поверхности резьбы, чтобы показать контакты внутри</translation>
    </message>
    <message>
        <source>Screw</source>
        <translation>Винт</translation>
    </message>
    <message>
        <source>Rollers</source>
        <translation>Ролики</translation>
    </message>
    <message>
        <source>Nut</source>
        <translation>Гайка</translation>
    </message>
    <message>
        <source>Click a contact point to see its load and pressure.</source>
        <translation>Щёлкните по точке контакта, чтобы увидеть её нагрузку и давление.</translation>
    </message>
    <message>
        <source>3D threads</source>
        <translation>Резьбы в 3D</translation>
    </message>
    <message>
        <source>Axial section</source>
        <translation>Осевое сечение</translation>
    </message>
    <message>
        <source>Loads</source>
        <translation>Нагрузки</translation>
    </message>
    <message>
        <source>Stiffness</source>
        <translation>Жёсткость</translation>
    </message>
    <message>
        <source>Monte Carlo</source>
        <translation>Монте-Карло</translation>
    </message>
    <message>
        <source>Convergence</source>
        <translation>Сходимость</translation>
    </message>
    <message>
        <source>All results</source>
        <translation>Все результаты</translation>
    </message>
    <message>
        <source>Centre distance %1 mm; lead angles screw %2°, roller %3°, nut %4°; nut travel %5 mm per screw turn; %6 turns per roller and side.</source>
        <translation>Межосевое расстояние %1 мм; углы подъёма: винт %2°, ролик %3°, гайка %4°; ход гайки %5 мм за оборот винта; %6 витков на ролик и сторону.</translation>
    </message>
    <message>
        <source>Invalid: %1</source>
        <translation>Ошибка: %1</translation>
    </message>
    <message>
        <source>Axial load per thread contact, screw–roller</source>
        <translation>Осевая нагрузка на контакт витков, винт — ролик</translation>
    </message>
    <message>
        <source>Axial load per thread contact, nut–roller</source>
        <translation>Осевая нагрузка на контакт витков, гайка — ролик</translation>
    </message>
    <message>
        <source>Run the study first: the report shows the results of the last run.</source>
        <translation>Сначала выполните расчёт: отчёт показывает результаты последнего расчёта.</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Рисунки</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Результаты</translation>
    </message>
    <message>
        <source>PRS</source>
        <translation>РВП</translation>
    </message>
</context>
</TS>
