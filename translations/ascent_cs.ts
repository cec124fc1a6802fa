<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="cs_CZ">
<context>
    <name>AtomicFile</name>
    <message>
        <source>%1: cannot be saved: %2</source>
        <translation>%1: nelze uložit: %2</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>disk je plný</translation>
    </message>
    <message>
        <source>the disk quota is used up</source>
        <translation>diskový limit (kvóta) je vyčerpán</translation>
    </message>
    <message>
        <source>the file would exceed the size limit of the process or file system</source>
        <translation>soubor by překročil limit velikosti procesu nebo souborového systému</translation>
    </message>
</context>
<context>
    <name>ChartExport</name>
    <message>
        <source>%1: exists and is not a folder</source>
        <translation>%1: existuje a není to složka</translation>
    </message>
    <message>
        <source>%1: the folder cannot be created</source>
        <translation>%1: složku nelze vytvořit</translation>
    </message>
    <message>
        <source>%1: the folder is not writable</source>
        <translation>%1: do složky nelze zapisovat</translation>
    </message>
    <message>
        <source>%1: the image cannot be encoded</source>
        <translation>%1: obrázek nelze zakódovat</translation>
    </message>
    <message>
        <source>V(t) and h(t) need the propellant mass flow ṁ_P of every stage.</source>
        <translation>V(t) a h(t) potřebují spotřebu pohonných látek ṁ_P každého stupně.</translation>
    </message>
    <message>
        <source>Staging needs two stages or more.</source>
        <translation>Stupňování potřebuje dva stupně nebo víc.</translation>
    </message>
    <message>
        <source>This chart needs the numerical flight: every stage needs its propellant mass flow ṁ_P.</source>
        <translation>Tento graf potřebuje numerický let: každý stupeň potřebuje spotřebu pohonných látek ṁ_P.</translation>
    </message>
    <message>
        <source>The flight conditions need an atmosphere (US 1976) along the flight, or a gravity turn.</source>
        <translation>Podmínky letu potřebují atmosféru (US 1976) podél letu, nebo gravitační obrat.</translation>
    </message>
    <message>
        <source>The flow regime needs an atmosphere (US 1976) along the flight.</source>
        <translation>Režim proudění potřebuje atmosféru (US 1976) podél letu.</translation>
    </message>
    <message>
        <source>No stage gives a polar (k or C_L*).</source>
        <translation>Žádný stupeň nezadává poláru (k nebo C_L*).</translation>
    </message>
    <message>
        <source>The orbit needs inverse-square gravity and a numerical flight that reaches its final burnout.</source>
        <translation>Oběžná dráha potřebuje gravitaci úměrnou 1/r² a numerický let, který dospěje k poslednímu dohoření.</translation>
    </message>
    <message>
        <source>The results of a sweep are drawn from the sweep&apos;s variants.</source>
        <translation>Výsledky studie se kreslí z jejích variant.</translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <source>Ascent: a calculator and plotter for the dynamics of rocket flight (chapter 4 of the textbook). Without options it opens the window.</source>
        <translation>Ascent: výpočet a grafy dynamiky letu rakety (4. kapitola učebnice). Bez voleb otevře okno.</translation>
    </message>
    <message>
        <source>List the built-in textbook examples.</source>
        <translation>Vypsat vestavěné příklady z učebnice.</translation>
    </message>
    <message>
        <source>Use the textbook example ID (4.1, 4.2, 4.3; &apos;all&apos; with --export-charts).</source>
        <translation>Použít příklad z učebnice s označením ID (4.1, 4.2, 4.3; &apos;all&apos; s --export-charts).</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Use the scenario file FILE (JSON).</source>
        <translation>Použít soubor scénáře SOUBOR (JSON).</translation>
    </message>
    <message>
        <source>FILE</source>
        <translation>SOUBOR</translation>
    </message>
    <message>
        <source>FORMAT</source>
        <translation>FORMÁT</translation>
    </message>
    <message>
        <source>DIR</source>
        <translation>SLOŽKA</translation>
    </message>
    <message>
        <source>Size of exported charts in pixels (default 1200x800).</source>
        <translation>Velikost exportovaných grafů v pixelech (výchozí 1200x800).</translation>
    </message>
    <message>
        <source>WxH</source>
        <translation>ŠxV</translation>
    </message>
    <message>
        <source>Language of the window, reports and charts: cs or en.</source>
        <translation>Jazyk okna, protokolů a grafů: cs nebo en.</translation>
    </message>
    <message>
        <source>LANG</source>
        <translation>JAZYK</translation>
    </message>
    <message>
        <source>Render the whole window offscreen into the PNG file FILE, then exit.</source>
        <translation>Vykreslit celé okno mimo obrazovku do souboru PNG SOUBOR a skončit.</translation>
    </message>
    <message>
        <source>A scenario file to open.</source>
        <translation>Soubor scénáře, který se má otevřít.</translation>
    </message>
    <message>
        <source>[file]</source>
        <translation>[soubor]</translation>
    </message>
    <message>
        <source>--language: must be cs or en, not &apos;%1&apos;</source>
        <translation>--language: musí být cs nebo en, ne &apos;%1&apos;</translation>
    </message>
    <message>
        <source>only one scenario file can be given, not %1</source>
        <translation>lze zadat jen jeden soubor scénáře, ne %1</translation>
    </message>
    <message>
        <source>--example and a scenario file exclude each other</source>
        <translation>--example a soubor scénáře se navzájem vylučují</translation>
    </message>
    <message>
        <source>--scenario and a positional file exclude each other</source>
        <translation>--scenario a soubor zadaný jako poziční argument se navzájem vylučují</translation>
    </message>
    <message>
        <source>--example: unknown example &apos;%1&apos;; the examples are 4.1, 4.2 and 4.3</source>
        <translation>--example: neznámý příklad &apos;%1&apos;; k dispozici jsou příklady 4.1, 4.2 a 4.3</translation>
    </message>
    <message>
        <source>--example all goes only with --export-charts</source>
        <translation>--example all lze použít jen s --export-charts</translation>
    </message>
    <message>
        <source>--size: must be WIDTHxHEIGHT in pixels, each from 16 to 10000, not &apos;%1&apos;</source>
        <translation>--size: musí mít tvar ŠÍŘKAxVÝŠKA v pixelech, každý rozměr od 16 do 10000, ne &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--export-charts needs --example or --scenario</source>
        <translation>--export-charts vyžaduje --example nebo --scenario</translation>
    </message>
    <message>
        <source>--report needs --example or --scenario</source>
        <translation>--report vyžaduje --example nebo --scenario</translation>
    </message>
    <message>
        <source>--size and --format go only with --export-charts or --screenshot</source>
        <translation>--size a --format lze použít jen s --export-charts nebo --screenshot</translation>
    </message>
    <message>
        <source>Export only these charts, by file name, separated by commas (e.g. velocity-altitude,staging).</source>
        <translation>Exportovat jen tyto grafy, podle názvu souboru, oddělené čárkami (např. velocity-altitude,staging).</translation>
    </message>
    <message>
        <source>NAMES</source>
        <translation>NÁZVY</translation>
    </message>
    <message>
        <source>--charts: unknown chart &apos;%1&apos;; the charts are %2</source>
        <translation>--charts: neznámý graf „%1“; grafy jsou %2</translation>
    </message>
    <message>
        <source>--charts goes only with --export-charts and names at least one chart</source>
        <translation>--charts lze použít jen s --export-charts a musí uvést aspoň jeden graf</translation>
    </message>
    <message>
        <source>Write the charts that apply (or those of --charts) into DIR without a window, then exit.</source>
        <translation>Zapsat grafy, které se ke vstupu hodí (nebo ty z --charts), do složky SLOŽKA bez otevření okna a skončit.</translation>
    </message>
    <message>
        <source>--%1: given more than once</source>
        <translation>--%1: zadáno víckrát</translation>
    </message>
    <message>
        <source>--list-examples goes only with --language, not with --%1</source>
        <translation>--list-examples lze použít jen s --language, ne s --%1</translation>
    </message>
    <message>
        <source>--screenshot and --%1 exclude each other</source>
        <translation>--screenshot a --%1 se navzájem vylučují</translation>
    </message>
    <message>
        <source>--format goes only with --export-charts; a screenshot is PNG, or BMP for a file name ending in .bmp</source>
        <translation>--format lze použít jen s --export-charts; snímek okna je PNG, nebo BMP pro název souboru končící .bmp</translation>
    </message>
    <message>
        <source>--list-examples goes only with --language, not with a scenario file</source>
        <translation>--list-examples lze použít jen s --language, ne se souborem scénáře</translation>
    </message>
    <message>
        <source>Write the worked solution into FILE, as HTML or PDF by its name&apos;s end (.html, .htm, .pdf), then exit; also with --report and --export-charts.</source>
        <translation>Zapsat postup řešení do souboru SOUBOR jako HTML nebo PDF podle konce jeho názvu (.html, .htm, .pdf) a skončit; lze i spolu s --report a --export-charts.</translation>
    </message>
    <message>
        <source>--worked-solution writes the page of one example or scenario, not of all</source>
        <translation>--worked-solution zapisuje postup řešení jednoho příkladu nebo scénáře, ne všech</translation>
    </message>
    <message>
        <source>--worked-solution: the file&apos;s name must end in .html, .htm or .pdf, not &apos;%1&apos;</source>
        <translation>--worked-solution: název souboru musí končit na .html, .htm nebo .pdf, ne &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--worked-solution needs --example or --scenario</source>
        <translation>--worked-solution vyžaduje --example nebo --scenario</translation>
    </message>
    <message>
        <source>no display found; --report, --export-charts, --export-data and --worked-solution work without one</source>
        <translation>nebyl nalezen žádný displej; --report, --export-charts, --export-data a --worked-solution fungují i bez něj</translation>
    </message>
    <message>
        <source>Print the report as json, text or csv (a row of the key results), then exit.</source>
        <translation>Vypsat protokol jako json, text nebo csv (řádek hlavních výsledků) a skončit.</translation>
    </message>
    <message>
        <source>Format of exported charts: png, svg, csv (the same in every language: &apos;.&apos; decimals, &apos;,&apos; between fields) or csv-local (a spreadsheet&apos;s in the language of --language); default png.</source>
        <translation>Formát exportovaných grafů: png, svg, csv (v každém jazyce stejný: desetinná tečka, pole oddělená &apos;,&apos;) nebo csv-local (pro tabulkový procesor v jazyce podle --language); výchozí png.</translation>
    </message>
    <message>
        <source>Write every sampled curve of the flight into FILE, a row per sample, as CSV or JSON by its name&apos;s end (.csv, .json), then exit; also with --report and --export-charts.</source>
        <translation>Zapsat všechny vzorkované křivky letu do souboru SOUBOR, řádek na každý vzorek, jako CSV nebo JSON podle konce názvu (.csv, .json) a skončit; lze i spolu s --report a --export-charts.</translation>
    </message>
    <message>
        <source>Solve the scenario for N values of one field from FROM to TO (PATH as in the scenario file, e.g. stages[0].structural_ratio) and add the results to the report (json or csv).</source>
        <translation>Vyřešit scénář pro N hodnot jednoho pole od OD do DO (CESTA jako v souboru scénáře, např. stages[0].structural_ratio) a přidat výsledky do protokolu (json nebo csv).</translation>
    </message>
    <message>
        <source>PATH=FROM:TO:N</source>
        <translation>CESTA=OD:DO:N</translation>
    </message>
    <message>
        <source>--export-data writes the flight of one example or scenario, not of all</source>
        <translation>--export-data zapisuje let jednoho příkladu nebo scénáře, ne všech</translation>
    </message>
    <message>
        <source>--sweep varies one example or scenario, not all</source>
        <translation>--sweep mění jeden příklad nebo scénář, ne všechny</translation>
    </message>
    <message>
        <source>--format: must be png, svg, csv or csv-local, not &apos;%1&apos;</source>
        <translation>--format: musí být png, svg, csv nebo csv-local, ne &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--report: must be json, text or csv, not &apos;%1&apos;</source>
        <translation>--report: musí být json, text nebo csv, ne &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--export-data: the file&apos;s name must end in .csv or .json, not &apos;%1&apos;</source>
        <translation>--export-data: název souboru musí končit na .csv nebo .json, ne &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--export-data needs --example or --scenario</source>
        <translation>--export-data vyžaduje --example nebo --scenario</translation>
    </message>
    <message>
        <source>ID|FILE</source>
        <translation>ID|SOUBOR</translation>
    </message>
    <message>
        <source>--compare needs the scenario to compare with as --example or --scenario</source>
        <translation>--compare vyžaduje scénář, s nímž se porovnává, jako --example nebo --scenario</translation>
    </message>
    <message>
        <source>Compare the input with these scenarios (example ids or files; the files may also follow as further arguments): the report (json or csv) gets one entry per scenario, in order, and --export-charts draws them over the input&apos;s charts.</source>
        <translation>Porovná vstup s těmito scénáři (čísla příkladů nebo soubory; soubory mohou následovat i jako další argumenty): zpráva (json nebo csv) dostane jeden záznam za každý scénář v pořadí a --export-charts je vykreslí přes grafy vstupu.</translation>
    </message>
    <message>
        <source>--compare goes with --report json or --report csv, or with --export-charts</source>
        <translation>--compare patří k --report json nebo --report csv, nebo k --export-charts</translation>
    </message>
    <message>
        <source>--compare goes only with --report json or csv and --export-charts</source>
        <translation>--compare jde jen s --report json nebo csv a s --export-charts</translation>
    </message>
    <message>
        <source>--compare compares one scenario with others, not --example all</source>
        <translation>--compare porovnává jeden scénář s jinými, ne --example all</translation>
    </message>
    <message>
        <source>--sweep goes with --report json or --report csv, or with --export-charts</source>
        <translation>--sweep patří k --report json nebo --report csv, nebo k --export-charts</translation>
    </message>
</context>
<context>
    <name>Comparison</name>
    <message>
        <source>launch mass m_0</source>
        <translation>vzletová hmotnost m_0</translation>
    </message>
    <message>
        <source>ideal velocity of the vehicle ΔV (4.13)</source>
        <translation>ideální rychlost rakety ΔV (4.13)</translation>
    </message>
    <message>
        <source>burnout altitude h_f</source>
        <translation>výška na konci hoření h_f</translation>
    </message>
    <message>
        <source>burnout time t_f</source>
        <translation>čas konce hoření t_f</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>vrchol dráhy h_max</translation>
    </message>
    <message>
        <source>time of the apogee</source>
        <translation>čas vrcholu dráhy</translation>
    </message>
    <message>
        <source>gravity loss</source>
        <translation>gravitační ztráta</translation>
    </message>
    <message>
        <source>drag loss</source>
        <translation>ztráta odporem</translation>
    </message>
    <message>
        <source>steering loss</source>
        <translation>ztráta řízením</translation>
    </message>
    <message>
        <source>maximum dynamic pressure q_max</source>
        <translation>největší dynamický tlak q_max</translation>
    </message>
    <message>
        <source>ΔV at the optimum split of the stage masses</source>
        <translation>ΔV při optimálním rozdělení hmotností stupňů</translation>
    </message>
    <message>
        <source>stage 1&apos;s mass m_1 at the optimum split</source>
        <translation>hmotnost 1. stupně m_1 při optimálním rozdělení</translation>
    </message>
    <message>
        <source>numerical flight</source>
        <translation>numerický let</translation>
    </message>
    <message>
        <source>closed form</source>
        <translation>analytické řešení</translation>
    </message>
    <message>
        <source>run</source>
        <translation>běh</translation>
    </message>
    <message>
        <source>numbers from</source>
        <translation>čísla z</translation>
    </message>
    <message>
        <source>difference to %1: %2</source>
        <translation>rozdíl proti %1: %2</translation>
    </message>
    <message>
        <source>error</source>
        <translation>chyba</translation>
    </message>
    <message>
        <source>burnout velocity V_f (4.100; with drag 4.70)</source>
        <translation>rychlost na konci hoření V_f (4.100; s odporem 4.70)</translation>
    </message>
</context>
<context>
    <name>FlightData</name>
    <message>
        <source>model</source>
        <translation>model</translation>
    </message>
    <message>
        <source>stage burning (0: none)</source>
        <translation>hořící stupeň (0: žádný)</translation>
    </message>
    <message>
        <source>acceleration (F cos α − D)/m [m/s²]</source>
        <translation>zrychlení (F cos α − D)/m [m/s²]</translation>
    </message>
    <message>
        <source>gravity loss so far ΔV_G [m/s]</source>
        <translation>dosavadní gravitační ztráty ΔV_G [m/s]</translation>
    </message>
    <message>
        <source>drag loss so far ΔV_D [m/s]</source>
        <translation>dosavadní aerodynamické ztráty ΔV_D [m/s]</translation>
    </message>
    <message>
        <source>steering loss so far ΔV_C [m/s]</source>
        <translation>dosavadní ztráty řízením ΔV_C [m/s]</translation>
    </message>
</context>
<context>
    <name>Headless</name>
    <message>
        <source>%1: cannot be written</source>
        <translation>%1: nelze zapsat</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>varování: %1</translation>
    </message>
    <message>
        <source>%1: is a folder, not a file</source>
        <translation>%1: je složka, ne soubor</translation>
    </message>
    <message>
        <source>%1: cannot be saved: its folder does not exist or is not writable</source>
        <translation>%1: nelze uložit: jeho složka neexistuje nebo do ní nelze zapisovat</translation>
    </message>
    <message>
        <source>scenario</source>
        <translation>scénář</translation>
    </message>
    <message>
        <source>Example %1</source>
        <translation>Příklad %1</translation>
    </message>
</context>
<context>
    <name>Messages</name>
    <message>
        <source>payload mass m_PL</source>
        <translation>užitečné zatížení m_PL</translation>
    </message>
    <message>
        <source>launch mass m_0</source>
        <translation>vzletová hmotnost m_0</translation>
    </message>
    <message>
        <source>standard gravity g_0</source>
        <translation>tíhové zrychlení g_0</translation>
    </message>
    <message>
        <source>Earth radius r_z</source>
        <translation>poloměr Země r_z</translation>
    </message>
    <message>
        <source>gravity model</source>
        <translation>model gravitace</translation>
    </message>
    <message>
        <source>atmosphere model</source>
        <translation>model atmosféry</translation>
    </message>
    <message>
        <source>title</source>
        <translation>název</translation>
    </message>
    <message>
        <source>stages</source>
        <translation>stupně</translation>
    </message>
    <message>
        <source>format version</source>
        <translation>verze formátu</translation>
    </message>
    <message>
        <source>samples per curve</source>
        <translation>počet bodů křivky</translation>
    </message>
    <message>
        <source>pitch-over</source>
        <translation>manévr náklonu</translation>
    </message>
    <message>
        <source>time t</source>
        <translation>čas t</translation>
    </message>
    <message>
        <source>flight-path angle γ</source>
        <translation>sklon dráhy letu γ</translation>
    </message>
    <message>
        <source>stage %1</source>
        <translation>%1. stupeň</translation>
    </message>
    <message>
        <source>%1 of stage %2</source>
        <translation>%1 %2. stupně</translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation>musí být konečné číslo</translation>
    </message>
    <message>
        <source>must be greater than zero (got %1)</source>
        <translation>musí být větší než nula (zadáno %1)</translation>
    </message>
    <message>
        <source>must not be negative (got %1)</source>
        <translation>nesmí být záporné (zadáno %1)</translation>
    </message>
    <message>
        <source>must be at most %1 (got %2)</source>
        <translation>smí být nejvýše %1 (zadáno %2)</translation>
    </message>
    <message>
        <source>must lie strictly between 0 and 1 (got %1)</source>
        <translation>musí ležet ostře mezi 0 a 1 (zadáno %1)</translation>
    </message>
    <message>
        <source>must be less than the stage mass %1 kg (got %2 kg)</source>
        <translation>musí být menší než hmotnost stupně %1 kg (zadáno %2 kg)</translation>
    </message>
    <message>
        <source>must be greater than the payload mass %1 kg (got %2 kg)</source>
        <translation>musí být větší než užitečné zatížení %1 kg (zadáno %2 kg)</translation>
    </message>
    <message>
        <source>is needed when the stage is given by its thrust</source>
        <translation>je třeba zadat, je-li stupeň zadán tahem</translation>
    </message>
    <message>
        <source>does not lift off: thrust %1 N &lt; weight %2 N</source>
        <translation>raketa nevzlétne: tah %1 N &lt; tíha %2 N</translation>
    </message>
    <message>
        <source>the vehicle needs at least one stage</source>
        <translation>raketa musí mít alespoň jeden stupeň</translation>
    </message>
    <message numerus="yes">
        <source>at most %n stage(s) are supported</source>
        <translation>
            <numerusform>lze zadat nejvýše %n stupeň</numerusform>
            <numerusform>lze zadat nejvýše %n stupně</numerusform>
            <numerusform>lze zadat nejvýše %n stupňů</numerusform>
        </translation>
    </message>
    <message>
        <source>is missing: give a stage as empty and propellant mass, or as stage mass and structural ratio</source>
        <translation>chybí: zadejte stupeň prázdnou hmotností a hmotností pohonných látek, nebo hmotností stupně a konstrukčním číslem</translation>
    </message>
    <message>
        <source>conflicts with the other mass keys: give either empty and propellant mass, or stage mass and structural ratio</source>
        <translation>je v rozporu s ostatními klíči hmotnosti: zadejte buď prázdnou hmotnost a hmotnost pohonných látek, nebo hmotnost stupně a konstrukční číslo</translation>
    </message>
    <message>
        <source>goes only with a single stage given by its structural ratio</source>
        <translation>lze použít jen s jediným stupněm zadaným konstrukčním číslem</translation>
    </message>
    <message>
        <source>must increase from row to row (got %1 after %2)</source>
        <translation>musí od řádku k řádku růst (zadáno %1 po %2)</translation>
    </message>
    <message>
        <source>%1 (%2): %3</source>
        <translation>%1 (%2): %3</translation>
    </message>
    <message>
        <source>angle of attack α</source>
        <translation>úhel náběhu α</translation>
    </message>
    <message>
        <source>must lie between −%1 and %1 (got %2)</source>
        <translation>musí ležet mezi −%1 a %1 (zadáno %2)</translation>
    </message>
    <message>
        <source>conflicts: give the polar by induced_drag_factor k or by optimal_lift_coefficient C_L*, not both (4.39)</source>
        <translation>je v rozporu: zadejte poláru buď faktorem indukovaného odporu induced_drag_factor k, nebo součinitelem optimal_lift_coefficient C_L*, ne obojím (4.39)</translation>
    </message>
    <message>
        <source>is needed with the stage&apos;s lift and polar keys</source>
        <translation>je potřeba k vztlakovým a polárovým klíčům stupně</translation>
    </message>
    <message>
        <source>needs a gravity turn (pitch_over): the vertical flight keeps α = 0</source>
        <translation>vyžaduje gravitační obrat (pitch_over): vertikální let drží α = 0</translation>
    </message>
    <message>
        <source>gives I_sp = F / ṁ_P = %1 m/s, more than the largest %2 m/s: the thrust is too large for the mass flow, or the mass flow too small</source>
        <translation>dává I_sp = F / ṁ_P = %1 m/s, víc než největší přípustných %2 m/s: tah je na tuto spotřebu příliš velký, nebo spotřeba příliš malá</translation>
    </message>
    <message>
        <source>gives the thrust F = I_sp · ṁ_P = %1 N, more than the largest %2 N: the mass flow is too large</source>
        <translation>dává tah F = I_sp · ṁ_P = %1 N, víc než největší přípustných %2 N: spotřeba je příliš velká</translation>
    </message>
    <message>
        <source>has no effect: at t = %1 s the rocket is not climbing (it falls back or has landed), so the flight stays vertical</source>
        <translation>nemá účinek: v čase t = %1 s raketa nestoupá (padá zpět nebo už dopadla), let proto zůstává svislý</translation>
    </message>
    <message>
        <source>payload ratio λ</source>
        <translation>dopravní číslo λ</translation>
    </message>
    <message>
        <source>%1 must be a finite number</source>
        <translation>%1 musí být konečné číslo</translation>
    </message>
    <message>
        <source>%1 must be greater than zero; you entered %2</source>
        <translation>%1 musí být větší než nula; zadali jste %2</translation>
    </message>
    <message>
        <source>%1 must not be negative; you entered %2</source>
        <translation>%1 nesmí být záporné; zadali jste %2</translation>
    </message>
    <message>
        <source>%1 must be at most %2; you entered %3</source>
        <translation>%1 smí být nejvýše %2; zadali jste %3</translation>
    </message>
    <message>
        <source>%1 must lie between 0 and 1; you entered %2</source>
        <translation>%1 musí ležet mezi 0 a 1; zadali jste %2</translation>
    </message>
    <message>
        <source>%1 must be less than the stage mass, %2 kg; you entered %3 kg</source>
        <translation>%1 musí být menší než hmotnost stupně, %2 kg; zadali jste %3 kg</translation>
    </message>
    <message>
        <source>%1 must be greater than the payload mass, %2 kg; you entered %3 kg</source>
        <translation>%1 musí být větší než užitečné zatížení, %2 kg; zadali jste %3 kg</translation>
    </message>
    <message>
        <source>%1 is required when the stage is given by its thrust</source>
        <translation>Je-li stupeň zadán tahem, je třeba zadat: %1</translation>
    </message>
    <message>
        <source>The rocket does not lift off: the thrust of stage 1, %1 N, is less than its weight, %2 N</source>
        <translation>Raketa nevzlétne: tah 1. stupně, %1 N, je menší než její tíha, %2 N</translation>
    </message>
    <message>
        <source>The rocket needs at least one stage</source>
        <translation>Raketa musí mít alespoň jeden stupeň</translation>
    </message>
    <message numerus="yes">
        <source>The rocket can have at most %n stage(s)</source>
        <translation>
            <numerusform>Raketa smí mít nejvýše %n stupeň</numerusform>
            <numerusform>Raketa smí mít nejvýše %n stupně</numerusform>
            <numerusform>Raketa smí mít nejvýše %n stupňů</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 is missing: give the empty mass m_E and the propellant mass m_P, or the stage mass m_i and the structural ratio ε</source>
        <translation>Chybí %1: zadejte prázdnou hmotnost m_E a hmotnost pohonných látek m_P, nebo hmotnost stupně m_i a konstrukční číslo ε</translation>
    </message>
    <message>
        <source>%1 conflicts with the other masses of the stage: give either m_E and m_P, or m_i and ε</source>
        <translation>%1 je v rozporu s ostatními hmotnostmi stupně: zadejte buď m_E a m_P, nebo m_i a ε</translation>
    </message>
    <message>
        <source>%1 is missing: give the specific impulse I_sp (in m/s or in s) or the thrust F</source>
        <translation>Chybí %1: zadejte specifický impulz I_sp (v m/s nebo v s), nebo tah F</translation>
    </message>
    <message>
        <source>%1 can be given only for a single stage given by its structural ratio ε</source>
        <translation>%1 lze zadat jen pro jediný stupeň zadaný konstrukčním číslem ε</translation>
    </message>
    <message>
        <source>%1 must increase from row to row; you entered %2 after %3</source>
        <translation>%1 musí od řádku k řádku růst; zadali jste %2 po %3</translation>
    </message>
    <message>
        <source>%1 must lie between −%2 and %2; you entered %3</source>
        <translation>%1 musí ležet mezi −%2 a %2; zadali jste %3</translation>
    </message>
    <message>
        <source>%1: give the polar either by k or by C_L*, not both (4.39)</source>
        <translation>%1: zadejte poláru buď součinitelem k, nebo C_L*, ne obojím (4.39)</translation>
    </message>
    <message>
        <source>%1 is required by the other lift values of the stage</source>
        <translation>Ostatní vztlakové údaje stupně vyžadují zadat: %1</translation>
    </message>
    <message>
        <source>%1 needs a gravity turn: a vertical flight keeps α = 0</source>
        <translation>%1 vyžaduje gravitační obrat: svislý let drží α = 0</translation>
    </message>
    <message>
        <source>%1 gives I_sp = F / ṁ_P = %2 m/s, more than the largest %3 m/s: the thrust is too large for the mass flow, or the mass flow too small</source>
        <translation>%1 dává I_sp = F / ṁ_P = %2 m/s, víc než největší přípustných %3 m/s: tah je na tuto spotřebu příliš velký, nebo spotřeba příliš malá</translation>
    </message>
    <message>
        <source>%1 gives the thrust F = I_sp · ṁ_P = %2 N, more than the largest %3 N: the mass flow is too large</source>
        <translation>%1 dává tah F = I_sp · ṁ_P = %2 N, víc než největší přípustných %3 N: spotřeba je příliš velká</translation>
    </message>
    <message>
        <source>%1 has no effect: at t = %2 s the rocket is not climbing, so the flight stays vertical</source>
        <translation>%1 nemá účinek: v čase t = %2 s raketa nestoupá, let proto zůstává svislý</translation>
    </message>
    <message>
        <source>%1 is required</source>
        <translation>Je třeba zadat: %1</translation>
    </message>
    <message>
        <source>%1 must be a number; you entered “%2”</source>
        <translation>%1 musí být číslo; zadali jste „%2“</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Earth&apos;s curvature</source>
        <translation>zakřivení Země</translation>
    </message>
    <message>
        <source>launch site</source>
        <translation>místo startu</translation>
    </message>
    <message>
        <source>launch site&apos;s latitude φ</source>
        <translation>zeměpisná šířka místa startu φ</translation>
    </message>
    <message>
        <source>launch azimuth A</source>
        <translation>azimut startu A</translation>
    </message>
    <message>
        <source>duration of the pitch-over</source>
        <translation>doba manévru náklonu</translation>
    </message>
    <message>
        <source>is missing: give one of isp, isp_seconds or thrust (or isp_vacuum, isp_vacuum_seconds or vacuum_thrust)</source>
        <translation>chybí: zadejte jedno z isp, isp_seconds nebo thrust (nebo isp_vacuum, isp_vacuum_seconds nebo vacuum_thrust)</translation>
    </message>
    <message>
        <source>conflicts: give only one of isp, isp_seconds, thrust, isp_vacuum, isp_vacuum_seconds or vacuum_thrust</source>
        <translation>je v rozporu: zadejte jen jedno z isp, isp_seconds, thrust, isp_vacuum, isp_vacuum_seconds nebo vacuum_thrust</translation>
    </message>
    <message>
        <source>goes only with an upper stage: the first stage ignites on the pad (got %1 s)</source>
        <translation>patří jen k vyššímu stupni: první stupeň se zapaluje na rampě (zadáno %1 s)</translation>
    </message>
    <message>
        <source>is too short: at t = %1 s the thrust cannot turn the flight that fast, even at an angle of attack of 90°</source>
        <translation>je příliš krátká: v čase t = %1 s tah nedokáže stočit let tak rychle ani při úhlu náběhu 90°</translation>
    </message>
    <message>
        <source>%1: give only one of I_sp in m/s, I_sp in s or the thrust F, at sea level or in vacuum</source>
        <translation>%1: zadejte jen jedno z I_sp v m/s, I_sp v s nebo tahu F, na hladině moře nebo ve vakuu</translation>
    </message>
    <message>
        <source>%1 can be given only for an upper stage: the first stage ignites on the pad; you entered %2 s</source>
        <translation>%1 lze zadat jen u vyššího stupně: první stupeň se zapaluje na rampě; zadali jste %2 s</translation>
    </message>
    <message>
        <source>The pitch-over is too fast for the rocket: at t = %1 s its thrust cannot turn the flight at that rate even at an angle of attack of 90°; give a longer duration of the pitch-over</source>
        <translation>Manévr náklonu je na raketu příliš rychlý: v čase t = %1 s její tah nedokáže stáčet let tak rychle ani při úhlu náběhu 90°; zadejte delší dobu manévru náklonu</translation>
    </message>
    <message>
        <source>is too long: the steered turn runs into a coast at t = %1 s, where no thrust can turn the flight</source>
        <translation>je příliš dlouhá: řízený obrat zasahuje v čase t = %1 s do letu setrvačností, kde let nemůže stáčet žádný tah</translation>
    </message>
    <message>
        <source>is too long: after a coast of %2 s the vehicle is back on the ground %1 s after the stage below burns out (closed form)</source>
        <translation>je příliš dlouhý: po letu setrvačností %2 s je raketa zpět na zemi %1 s po dohoření stupně pod ním (analytické řešení)</translation>
    </message>
    <message>
        <source>The steered pitch-over lasts into a coast: at t = %1 s no engine burns to turn the flight; give a shorter duration of the pitch-over, ending before then</source>
        <translation>Řízený manévr náklonu trvá až do letu setrvačností: v čase t = %1 s nehoří žádný motor, který by let stáčel; zadejte kratší dobu manévru náklonu, která skončí dříve</translation>
    </message>
    <message>
        <source>%1 is too long: after a coast of %3 s the vehicle falls back to the ground %2 s after the stage below burns out, before this stage can lift it again; give a shorter coast</source>
        <translation>%1 je příliš dlouhý: po letu setrvačností %3 s raketa dopadne na zem %2 s po dohoření stupně pod ním, dříve než ji tento stupeň znovu zvedne; zadejte kratší let setrvačností</translation>
    </message>
    <message>
        <source>is not given, yet the stage&apos;s propulsion is a vacuum figure: without it the thrust stays the vacuum thrust at every altitude (F = F_vac − p_a S_e)</source>
        <translation>není zadána, přestože pohon stupně je zadán vakuovou hodnotou: bez ní zůstává tah v každé výšce vakuový (F = F_vac − p_a S_e)</translation>
    </message>
    <message>
        <source>%1 is not given, yet the stage&apos;s propulsion is a vacuum figure: its thrust stays the vacuum thrust at every altitude. Give S_e for the thrust to fall with the air&apos;s pressure (F = F_vac − p_a S_e).</source>
        <translation>%1 není zadána, přestože pohon stupně je zadán vakuovou hodnotou: tah tak zůstává v každé výšce vakuový. Zadejte S_e, aby tah klesal s tlakem vzduchu (F = F_vac − p_a S_e).</translation>
    </message>
</context>
<context>
    <name>QCommandLineParser</name>
    <message>
        <source>Displays help on commandline options.</source>
        <translation>Zobrazit nápovědu k volbám příkazového řádku.</translation>
    </message>
    <message>
        <source>Displays help including Qt specific options.</source>
        <translation>Zobrazit nápovědu včetně voleb specifických pro Qt.</translation>
    </message>
</context>
<context>
    <name>QuickReference</name>
    <message>
        <source>Motion of a body of variable mass</source>
        <translation>Pohyb tělesa s proměnlivou hmotností</translation>
    </message>
    <message>
        <source>Meshchersky&apos;s equation</source>
        <translation>Meščerského rovnice</translation>
    </message>
    <message>
        <source>Tsiolkovsky&apos;s equation, ideal velocity of one stage</source>
        <translation>Ciolkovského rovnice, ideální charakteristická rychlost jednoho stupně</translation>
    </message>
    <message>
        <source>ideal velocity of n stages</source>
        <translation>ideální charakteristická rychlost n stupňů</translation>
    </message>
    <message>
        <source>Thrust and impulse</source>
        <translation>Tah a impuls</translation>
    </message>
    <message>
        <source>thrust</source>
        <translation>tah</translation>
    </message>
    <message>
        <source>effective exhaust velocity</source>
        <translation>efektivní výtoková rychlost</translation>
    </message>
    <message>
        <source>thrust with altitude</source>
        <translation>tah v závislosti na výšce</translation>
    </message>
    <message>
        <source>specific impulse</source>
        <translation>specifický impuls</translation>
    </message>
    <message>
        <source>burn time</source>
        <translation>doba hoření</translation>
    </message>
    <message>
        <source>Aerodynamics</source>
        <translation>Aerodynamika</translation>
    </message>
    <message>
        <source>aerodynamic forces</source>
        <translation>aerodynamické síly</translation>
    </message>
    <message>
        <source>Mach number</source>
        <translation>Machovo číslo</translation>
    </message>
    <message>
        <source>Reynolds number</source>
        <translation>Reynoldsovo číslo</translation>
    </message>
    <message>
        <source>Knudsen number</source>
        <translation>Knudsenovo číslo</translation>
    </message>
    <message>
        <source>drag polar</source>
        <translation>aerodynamická polára</translation>
    </message>
    <message>
        <source>lift coefficient of the best glide</source>
        <translation>součinitel vztlaku při maximální klouzavosti</translation>
    </message>
    <message>
        <source>maximum lift-to-drag ratio</source>
        <translation>maximální aerodynamická jemnost</translation>
    </message>
    <message>
        <source>Equations of motion</source>
        <translation>Pohybové rovnice</translation>
    </message>
    <message>
        <source>along the flight path</source>
        <translation>ve směru dráhy letu</translation>
    </message>
    <message>
        <source>across the flight path</source>
        <translation>kolmo k dráze letu</translation>
    </message>
    <message>
        <source>velocity with drag and gravity losses</source>
        <translation>rychlost s aerodynamickými a gravitačními ztrátami</translation>
    </message>
    <message>
        <source>drag and gravity losses</source>
        <translation>aerodynamické a gravitační ztráty</translation>
    </message>
    <message>
        <source>Mass structure</source>
        <translation>Hmotnostní struktura</translation>
    </message>
    <message>
        <source>launch mass</source>
        <translation>vzletová hmotnost</translation>
    </message>
    <message>
        <source>existence equation</source>
        <translation>rovnice existence</translation>
    </message>
    <message>
        <source>mass ratio</source>
        <translation>hmotnostní číslo</translation>
    </message>
    <message>
        <source>payload ratio</source>
        <translation>dopravní číslo</translation>
    </message>
    <message>
        <source>structural ratio</source>
        <translation>konstrukční číslo</translation>
    </message>
    <message>
        <source>mass ratio from λ and ε</source>
        <translation>hmotnostní číslo z λ a ε</translation>
    </message>
    <message>
        <source>Fig. 4-11</source>
        <translation>obr. 4-11</translation>
    </message>
    <message>
        <source>payload of a sub-rocket</source>
        <translation>užitečné zatížení subrakety</translation>
    </message>
    <message>
        <source>Vertical ascent, constant g</source>
        <translation>Vertikální vzlet, konstantní g</translation>
    </message>
    <message>
        <source>velocity</source>
        <translation>rychlost</translation>
    </message>
    <message>
        <source>burnout velocity</source>
        <translation>finální rychlost</translation>
    </message>
    <message>
        <source>altitude</source>
        <translation>výška</translation>
    </message>
    <message>
        <source>burnout altitude</source>
        <translation>finální výška</translation>
    </message>
    <message>
        <source>coasting flight</source>
        <translation>pasivní část letu</translation>
    </message>
    <message>
        <source>time of apogee</source>
        <translation>čas dosažení dostupu</translation>
    </message>
    <message>
        <source>apogee (absolute ceiling)</source>
        <translation>absolutní dostup</translation>
    </message>
    <message>
        <source>apogee by the energy method</source>
        <translation>absolutní dostup energetickou metodou</translation>
    </message>
    <message>
        <source>Equations of chapter 4</source>
        <translation>Rovnice 4. kapitoly</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>Example 4.1: single-stage sounding rocket, vertical ascent</source>
        <translation>Příklad 4.1: jednostupňová sondážní raketa, vertikální vzlet</translation>
    </message>
    <message>
        <source>Example 4.2: two-stage sounding rocket, vertical ascent</source>
        <translation>Příklad 4.2: dvoustupňová sondážní raketa, vertikální vzlet</translation>
    </message>
    <message>
        <source>Example 4.3: one stage versus two stages</source>
        <translation>Příklad 4.3: jednostupňová a dvoustupňová raketa</translation>
    </message>
    <message>
        <source>propellant mass</source>
        <translation>hmotnost pohonných látek</translation>
    </message>
    <message>
        <source>burn time</source>
        <translation>doba hoření</translation>
    </message>
    <message>
        <source>burnout velocity</source>
        <translation>finální rychlost</translation>
    </message>
    <message>
        <source>burnout mass</source>
        <translation>finální hmotnost</translation>
    </message>
    <message>
        <source>mass ratio</source>
        <translation>hmotnostní číslo</translation>
    </message>
    <message>
        <source>burnout altitude</source>
        <translation>finální výška</translation>
    </message>
    <message>
        <source>apogee (absolute ceiling)</source>
        <translation>absolutní dostup</translation>
    </message>
    <message>
        <source>apogee by the energy method</source>
        <translation>absolutní dostup energetickou metodou</translation>
    </message>
    <message>
        <source>time of apogee</source>
        <translation>čas dosažení dostupu</translation>
    </message>
    <message>
        <source>specific impulse of the stage</source>
        <translation>specifický impuls stupně</translation>
    </message>
    <message>
        <source>burn time of the stage</source>
        <translation>doba hoření stupně</translation>
    </message>
    <message>
        <source>payload of the sub-rocket</source>
        <translation>užitečné zatížení subrakety</translation>
    </message>
    <message>
        <source>launch mass of the sub-rocket</source>
        <translation>počáteční hmotnost subrakety</translation>
    </message>
    <message>
        <source>burnout velocity of the stage</source>
        <translation>finální rychlost stupně</translation>
    </message>
    <message>
        <source>burnout altitude of the stage</source>
        <translation>finální výška stupně</translation>
    </message>
    <message>
        <source>burnout velocity of the single stage</source>
        <translation>finální rychlost jednostupňové rakety</translation>
    </message>
    <message>
        <source>launch mass</source>
        <translation>vzletová hmotnost</translation>
    </message>
    <message>
        <source>empty mass</source>
        <translation>prázdná hmotnost</translation>
    </message>
    <message>
        <source>dimensionless empty mass</source>
        <translation>bezrozměrová prázdná hmotnost</translation>
    </message>
    <message>
        <source>dimensionless propellant mass</source>
        <translation>bezrozměrová hmotnost pohonných látek</translation>
    </message>
    <message>
        <source>existence equation</source>
        <translation>rovnice existence</translation>
    </message>
    <message>
        <source>payload ratio</source>
        <translation>dopravní číslo</translation>
    </message>
    <message>
        <source>stage mass</source>
        <translation>hmotnost stupně</translation>
    </message>
    <message>
        <source>empty mass of the stage</source>
        <translation>prázdná hmotnost stupně</translation>
    </message>
    <message>
        <source>propellant mass of the stage</source>
        <translation>hmotnost pohonných látek stupně</translation>
    </message>
    <message>
        <source>mass ratio of the stage</source>
        <translation>hmotnostní číslo stupně</translation>
    </message>
    <message>
        <source>payload ratio of the stage</source>
        <translation>dopravní číslo stupně</translation>
    </message>
    <message>
        <source>ideal velocity of the two stages</source>
        <translation>ideální charakteristická rychlost dvoustupňové rakety</translation>
    </message>
    <message>
        <source>gain of two stages over one</source>
        <translation>zisk dvou stupňů oproti jednomu</translation>
    </message>
    <message>
        <source>optimal mass of the second stage</source>
        <translation>optimální hmotnost druhého stupně</translation>
    </message>
    <message>
        <source>ideal velocity of the optimal split</source>
        <translation>ideální charakteristická rychlost při optimálním rozdělení</translation>
    </message>
    <message>
        <source>Ascent report</source>
        <translation>Protokol Ascent</translation>
    </message>
    <message>
        <source>Gravity: %1</source>
        <translation>Gravitace: %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>žádná</translation>
    </message>
    <message>
        <source>constant, g0 = %1 m/s²</source>
        <translation>konstantní, g0 = %1 m/s²</translation>
    </message>
    <message>
        <source>inverse square</source>
        <translation>úměrná 1/r²</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Raketa</translation>
    </message>
    <message>
        <source>launch mass m_0</source>
        <translation>vzletová hmotnost m_0</translation>
    </message>
    <message>
        <source>payload mass m_PL</source>
        <translation>užitečné zatížení m_PL</translation>
    </message>
    <message>
        <source>final mass</source>
        <translation>finální hmotnost</translation>
    </message>
    <message>
        <source>ideal velocity ΔV (4.13)</source>
        <translation>ideální charakteristická rychlost ΔV (4.13)</translation>
    </message>
    <message>
        <source>burnout time t_f</source>
        <translation>čas dohoření t_f</translation>
    </message>
    <message>
        <source>burnout velocity V_f</source>
        <translation>finální rychlost V_f</translation>
    </message>
    <message>
        <source>burnout altitude h_f</source>
        <translation>finální výška h_f</translation>
    </message>
    <message>
        <source>apogee h_max, closed form (4.109)</source>
        <translation>absolutní dostup h_max, analyticky (4.109)</translation>
    </message>
    <message>
        <source>apogee h_max, energy method (4.110)</source>
        <translation>absolutní dostup h_max, energetickou metodou (4.110)</translation>
    </message>
    <message>
        <source>time of apogee t_max</source>
        <translation>čas dosažení dostupu t_max</translation>
    </message>
    <message>
        <source>gravity loss ΔV_G (4.72)</source>
        <translation>gravitační ztráty ΔV_G (4.72)</translation>
    </message>
    <message>
        <source>drag loss ΔV_D (4.71)</source>
        <translation>aerodynamické ztráty ΔV_D (4.71)</translation>
    </message>
    <message>
        <source>Stage %1</source>
        <translation>%1. stupeň</translation>
    </message>
    <message>
        <source>launch mass of the sub-rocket m_0%1</source>
        <translation>počáteční hmotnost subrakety m_0%1</translation>
    </message>
    <message>
        <source>empty mass m_E</source>
        <translation>prázdná hmotnost m_E</translation>
    </message>
    <message>
        <source>propellant mass m_P</source>
        <translation>hmotnost pohonných látek m_P</translation>
    </message>
    <message>
        <source>payload of the sub-rocket m_PL (4.88)</source>
        <translation>užitečné zatížení subrakety m_PL (4.88)</translation>
    </message>
    <message>
        <source>burnout mass m_f</source>
        <translation>finální hmotnost m_f</translation>
    </message>
    <message>
        <source>mass ratio μ (4.76)</source>
        <translation>hmotnostní číslo μ (4.76)</translation>
    </message>
    <message>
        <source>payload ratio λ (4.78)</source>
        <translation>dopravní číslo λ (4.78)</translation>
    </message>
    <message>
        <source>structural ratio ε (4.82)</source>
        <translation>konstrukční číslo ε (4.82)</translation>
    </message>
    <message>
        <source>specific impulse I_sp</source>
        <translation>specifický impuls I_sp</translation>
    </message>
    <message>
        <source>thrust F</source>
        <translation>tah F</translation>
    </message>
    <message>
        <source>mass flow ṁ_P</source>
        <translation>spotřeba pohonných látek ṁ_P</translation>
    </message>
    <message>
        <source>burn time t_f (4.99)</source>
        <translation>doba hoření t_f (4.99)</translation>
    </message>
    <message>
        <source>thrust-to-weight at ignition</source>
        <translation>poměr tahu a tíhy při zapálení</translation>
    </message>
    <message>
        <source>ideal velocity (4.8)</source>
        <translation>ideální charakteristická rychlost (4.8)</translation>
    </message>
    <message>
        <source>Staging</source>
        <translation>Rozdělení na stupně</translation>
    </message>
    <message>
        <source>the same masses as one stage</source>
        <translation>jednostupňová raketa týchž hmotností</translation>
    </message>
    <message>
        <source>optimal split</source>
        <translation>při optimálním rozdělení</translation>
    </message>
    <message>
        <source>optimal mass of stage %1</source>
        <translation>optimální hmotnost %1. stupně</translation>
    </message>
    <message>
        <source>Textbook check (printed / computed)</source>
        <translation>Kontrola s učebnicí (učebnice / výpočet)</translation>
    </message>
    <message>
        <source>agrees</source>
        <translation>souhlasí</translation>
    </message>
    <message>
        <source>DISAGREES</source>
        <translation>NESOUHLASÍ</translation>
    </message>
    <message>
        <source>Not printed in the book, computed here</source>
        <translation>V učebnici neuvedeno, vypočteno zde</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Varování: %1</translation>
    </message>
    <message>
        <source>Atmosphere: %1</source>
        <translation>Atmosféra: %1</translation>
    </message>
    <message>
        <source>US Standard Atmosphere 1976</source>
        <translation>standardní atmosféra USA 1976</translation>
    </message>
    <message>
        <source>drag</source>
        <translation>aerodynamický odpor</translation>
    </message>
    <message>
        <source>inverse-square gravity</source>
        <translation>gravitace úměrná 1/r²</translation>
    </message>
    <message>
        <source>thrust with altitude</source>
        <translation>tah v závislosti na výšce</translation>
    </message>
    <message>
        <source>gravity turn</source>
        <translation>gravitační obrat</translation>
    </message>
    <message>
        <source>Values from the numerical trajectory (%1)</source>
        <translation>Hodnoty z numerického výpočtu trajektorie (%1)</translation>
    </message>
    <message>
        <source>Values from the closed form: vertical flight, constant g, no air</source>
        <translation>Hodnoty z analytického řešení: vertikální let, konstantní g, bez atmosféry</translation>
    </message>
    <message>
        <source>apogee h_max, numerical</source>
        <translation>absolutní dostup h_max, numericky</translation>
    </message>
    <message>
        <source>steering loss ΔV_C</source>
        <translation>ztráty řízením ΔV_C</translation>
    </message>
    <message>
        <source>Trajectory (numerical)</source>
        <translation>Trajektorie (numerický výpočet)</translation>
    </message>
    <message>
        <source>max dynamic pressure q_max</source>
        <translation>maximální dynamický tlak q_max</translation>
    </message>
    <message>
        <source>time of max dynamic pressure</source>
        <translation>čas maximálního dynamického tlaku</translation>
    </message>
    <message>
        <source>altitude of max dynamic pressure</source>
        <translation>výška maximálního dynamického tlaku</translation>
    </message>
    <message>
        <source>max acceleration (F − D)/m</source>
        <translation>maximální zrychlení (F − D)/m</translation>
    </message>
    <message>
        <source>max acceleration in multiples of g0</source>
        <translation>maximální zrychlení v násobcích g0</translation>
    </message>
    <message>
        <source>burnout downrange</source>
        <translation>vodorovná vzdálenost při dohoření</translation>
    </message>
    <message>
        <source>burnout flight-path angle γ_f</source>
        <translation>sklon dráhy letu při dohoření γ_f</translation>
    </message>
    <message>
        <source>apogee downrange</source>
        <translation>vodorovná vzdálenost v dostupu</translation>
    </message>
    <message>
        <source>impact time</source>
        <translation>čas dopadu</translation>
    </message>
    <message>
        <source>impact downrange</source>
        <translation>vodorovná vzdálenost dopadu</translation>
    </message>
    <message>
        <source>no impact: the rocket escapes</source>
        <translation>bez dopadu: raketa unikne z gravitačního pole</translation>
    </message>
    <message>
        <source>no impact: without gravity nothing brings it back</source>
        <translation>bez dopadu: bez gravitace ji nic nevrátí zpět</translation>
    </message>
    <message>
        <source>the integration stopped early</source>
        <translation>integrace skončila předčasně</translation>
    </message>
    <message>
        <source>velocity gained from the thrust at altitude (4.25)</source>
        <translation>rychlost získaná barometrickým přírůstkem tahu (4.25)</translation>
    </message>
    <message>
        <source>Closed form / numerical</source>
        <translation>Analyticky / numericky</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>absolutní dostup h_max</translation>
    </message>
    <message>
        <source>burnout velocity, closed form</source>
        <translation>finální rychlost, analyticky</translation>
    </message>
    <message>
        <source>burnout altitude, closed form</source>
        <translation>finální výška, analyticky</translation>
    </message>
    <message>
        <source>burnout velocity, numerical</source>
        <translation>finální rychlost, numericky</translation>
    </message>
    <message>
        <source>burnout altitude, numerical</source>
        <translation>finální výška, numericky</translation>
    </message>
    <message>
        <source>burnout flight-path angle, numerical</source>
        <translation>sklon dráhy letu při dohoření, numericky</translation>
    </message>
    <message>
        <source>no impact within %1 h of coasting</source>
        <translation>bez dopadu během %1 h pasivního letu</translation>
    </message>
    <message>
        <source>angle of attack α = %1°</source>
        <translation>úhel náběhu α = %1°</translation>
    </message>
    <message>
        <source>lift</source>
        <translation>vztlak</translation>
    </message>
    <message>
        <source>max acceleration |F + L + D|/m (4.60, 4.61)</source>
        <translation>maximální zrychlení |F + L + D|/m (4.60, 4.61)</translation>
    </message>
    <message>
        <source>max lift L_max (4.27)</source>
        <translation>maximální vztlak L_max (4.27)</translation>
    </message>
    <message>
        <source>time of max lift</source>
        <translation>čas maximálního vztlaku</translation>
    </message>
    <message>
        <source>altitude of max lift</source>
        <translation>výška maximálního vztlaku</translation>
    </message>
    <message>
        <source>lift-to-drag ratio at burnout L/D (4.36)</source>
        <translation>aerodynamická jemnost při dohoření L/D (4.36)</translation>
    </message>
    <message>
        <source>Example %1</source>
        <translation>Příklad %1</translation>
    </message>
    <message>
        <source>angle of attack α</source>
        <translation>úhel náběhu α</translation>
    </message>
    <message>
        <source>mass of the stages without the payload</source>
        <translation>hmotnost stupňů bez užitečného zatížení</translation>
    </message>
    <message>
        <source>velocity during the burn</source>
        <translation>rychlost během hoření</translation>
    </message>
    <message>
        <source>Erratum: the book prints %1 m, one digit wrong; the energy method gives exactly the %2 m of (4.109).</source>
        <translation>Chyba v učebnici: uvedeno %1 m s jednou chybnou číslicí; energetická metoda dává přesně %2 m jako (4.109).</translation>
    </message>
    <message>
        <source>Erratum: the book&apos;s h₂(t) leaves out V_f1·(t − t_f1), the height the second stage gains from the velocity it starts with, and misplaces a bracket in step m); %1 m is what that flawed formula gives.</source>
        <translation>Chyba v učebnici: vztah pro h₂(t) vynechává člen V_f1·(t − t_f1), tj. výšku, kterou druhý stupeň získá díky své počáteční rychlosti, a v kroku m) má špatně umístěnou závorku; %1 m dává právě tento chybný vztah.</translation>
    </message>
    <message>
        <source>Erratum: step %1) computes the %2 %3 by (%4), which is another equation; it is (%5).</source>
        <translation>Chyba v učebnici: krok %1) počítá %2 %3 podle (%4), což je jiná rovnice; správně je to (%5).</translation>
    </message>
    <message>
        <source>round Earth</source>
        <translation>kulatá Země</translation>
    </message>
    <message>
        <source>inertial velocity v</source>
        <translation>inerciální rychlost v</translation>
    </message>
    <message>
        <source>eccentricity e</source>
        <translation>excentricita e</translation>
    </message>
    <message>
        <source>perigee altitude</source>
        <translation>výška perigea</translation>
    </message>
    <message>
        <source>apogee altitude</source>
        <translation>výška apogea</translation>
    </message>
    <message>
        <source>period</source>
        <translation>oběžná doba</translation>
    </message>
    <message>
        <source>it escapes: the energy is positive</source>
        <translation>uniká: energie je kladná</translation>
    </message>
    <message>
        <source>it reaches orbit: the perigee is above %1 km</source>
        <translation>dosáhne oběžné dráhy: perigeum je nad %1 km</translation>
    </message>
    <message>
        <source>it does not reach orbit: the perigee is below %1 km</source>
        <translation>nedosáhne oběžné dráhy: perigeum je pod %1 km</translation>
    </message>
    <message>
        <source>Orbit at burnout (two bodies, GM = g0 R², the Earth&apos;s rotation added)</source>
        <translation>Dráha po dohoření (problém dvou těles, GM = g0 R², se započtením rotace Země)</translation>
    </message>
    <message>
        <source>circular velocity √(GM/r) at burnout</source>
        <translation>kruhová rychlost √(GM/r) ve výšce dohoření</translation>
    </message>
    <message>
        <source>the numerical flight, over an Earth that does not turn, comes down at t = %1 s: the Earth&apos;s rotation added here is what keeps the vehicle up</source>
        <translation>numerický let nad Zemí, která se neotáčí, dopadne v čase t = %1 s: na dráze ji udrží rotace Země, přičtená zde</translation>
    </message>
    <message>
        <source>gravity turn after a steered pitch-over</source>
        <translation>gravitační obrat po řízeném manévru náklonu</translation>
    </message>
</context>
<context>
    <name>ScenarioFile</name>
    <message>
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <source>a boolean</source>
        <translation>logická hodnota</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>číslo</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>řetězec</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>pole</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>objekt</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nic</translation>
    </message>
    <message>
        <source>must be a number, not %1</source>
        <translation>musí být číslo, ne %1</translation>
    </message>
    <message>
        <source>must be a string, not %1</source>
        <translation>musí být řetězec, ne %1</translation>
    </message>
    <message>
        <source>%1: unknown key, ignored</source>
        <translation>%1: neznámý klíč, přeskočen</translation>
    </message>
    <message>
        <source>must be an object, not %1</source>
        <translation>musí být objekt, ne %1</translation>
    </message>
    <message>
        <source>must be a pair [Mach, C_D]</source>
        <translation>musí být dvojice [Mach, C_D]</translation>
    </message>
    <message>
        <source>must have at least one row</source>
        <translation>musí mít alespoň jeden řádek</translation>
    </message>
    <message>
        <source>must be a whole number from 1</source>
        <translation>musí být celé číslo od 1</translation>
    </message>
    <message>
        <source>is %1, newer than this version of Ascent reads (%2)</source>
        <translation>je %1, tedy novější, než umí číst tato verze programu Ascent (%2)</translation>
    </message>
    <message>
        <source>must be &quot;constant&quot;, &quot;none&quot; or &quot;inverse_square&quot;, not &quot;%1&quot;</source>
        <translation>musí být &quot;constant&quot;, &quot;none&quot; nebo &quot;inverse_square&quot;, ne &quot;%1&quot;</translation>
    </message>
    <message>
        <source>must be &quot;us1976&quot; or &quot;none&quot;, not &quot;%1&quot;</source>
        <translation>musí být &quot;us1976&quot; nebo &quot;none&quot;, ne &quot;%1&quot;</translation>
    </message>
    <message>
        <source>is missing</source>
        <translation>chybí</translation>
    </message>
    <message>
        <source>must be a whole number from 2 to 100000</source>
        <translation>musí být celé číslo od 2 do 100000</translation>
    </message>
    <message>
        <source>must be an array, not %1</source>
        <translation>musí být pole, ne %1</translation>
    </message>
    <message>
        <source>the file is larger than %1 KiB</source>
        <translation>soubor je větší než %1 KiB</translation>
    </message>
    <message>
        <source>the file is not UTF-8 text</source>
        <translation>soubor není text v kódování UTF-8</translation>
    </message>
    <message>
        <source>line %1, column %2: invalid JSON: %3</source>
        <translation>řádek %1, sloupec %2: neplatný JSON: %3</translation>
    </message>
    <message>
        <source>the file must hold one JSON object</source>
        <translation>soubor musí obsahovat jeden objekt JSON</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: soubor neexistuje</translation>
    </message>
    <message>
        <source>%1: is a folder, not a scenario file</source>
        <translation>%1: je to složka, ne soubor scénáře</translation>
    </message>
    <message>
        <source>%1: the file is larger than %2 KiB</source>
        <translation>%1: soubor je větší než %2 KiB</translation>
    </message>
    <message>
        <source>%1: cannot be read: %2</source>
        <translation>%1: nelze přečíst: %2</translation>
    </message>
    <message>
        <source>has a title with no language code</source>
        <translation>má název bez kódu jazyka</translation>
    </message>
    <message>
        <source>standard input: cannot be read: %1</source>
        <translation>standardní vstup: nelze přečíst: %1</translation>
    </message>
    <message>
        <source>standard input: larger than %1 KiB</source>
        <translation>standardní vstup: větší než %1 KiB</translation>
    </message>
    <message>
        <source>standard input</source>
        <translation>standardní vstup</translation>
    </message>
    <message>
        <source>%1: is not a regular file (a pipe or a device); &apos;-&apos; reads standard input</source>
        <translation>%1: není běžný soubor (je to roura nebo zařízení); &apos;-&apos; čte standardní vstup</translation>
    </message>
    <message>
        <source>must be true or false, not %1</source>
        <translation>musí být true nebo false, ne %1</translation>
    </message>
    <message>
        <source>holds %1 runs; at most %2 can be pinned</source>
        <translation>obsahuje %1 běhů; připnout lze nejvýše %2</translation>
    </message>
    <message>
        <source>a pinned run cannot hold pinned runs of its own</source>
        <translation>připnutý běh nemůže mít vlastní připnuté běhy</translation>
    </message>
</context>
<context>
    <name>StageField</name>
    <message>
        <source>empty mass m_E</source>
        <translation>prázdná hmotnost m_E</translation>
    </message>
    <message>
        <source>m_E (kg)</source>
        <translation>m_E (kg)</translation>
    </message>
    <message>
        <source>Empty mass m_E of the stage in kg: structure, tanks and engines, (4.73)</source>
        <translation>Prázdná hmotnost stupně m_E v kg: konstrukce, nádrže a motory, (4.73)</translation>
    </message>
    <message>
        <source>empty mass m_E in kilograms</source>
        <translation>prázdná hmotnost m_E v kilogramech</translation>
    </message>
    <message>
        <source>propellant mass m_P</source>
        <translation>hmotnost pohonných látek m_P</translation>
    </message>
    <message>
        <source>m_P (kg)</source>
        <translation>m_P (kg)</translation>
    </message>
    <message>
        <source>Propellant mass m_P of the stage in kg, (4.73)</source>
        <translation>Hmotnost pohonných látek stupně m_P v kg, (4.73)</translation>
    </message>
    <message>
        <source>propellant mass m_P in kilograms</source>
        <translation>hmotnost pohonných látek m_P v kilogramech</translation>
    </message>
    <message>
        <source>stage mass m_i</source>
        <translation>hmotnost stupně m_i</translation>
    </message>
    <message>
        <source>m_i (kg)</source>
        <translation>m_i (kg)</translation>
    </message>
    <message>
        <source>Stage mass m_i = m_E + m_P in kg, without what the stage carries, (4.88)</source>
        <translation>Hmotnost stupně m_i = m_E + m_P v kg, bez toho, co stupeň nese, (4.88)</translation>
    </message>
    <message>
        <source>stage mass m_i in kilograms</source>
        <translation>hmotnost stupně m_i v kilogramech</translation>
    </message>
    <message>
        <source>structural ratio ε</source>
        <translation>konstrukční číslo ε</translation>
    </message>
    <message>
        <source>ε</source>
        <translation>ε</translation>
    </message>
    <message>
        <source>Structural ratio ε = m_E / (m_E + m_P), between 0 and 1, (4.82)</source>
        <translation>Konstrukční číslo ε = m_E / (m_E + m_P), mezi 0 a 1, (4.82)</translation>
    </message>
    <message>
        <source>specific impulse I_sp</source>
        <translation>specifický impuls I_sp</translation>
    </message>
    <message>
        <source>I_sp (m/s)</source>
        <translation>I_sp (m/s)</translation>
    </message>
    <message>
        <source>Specific impulse I_sp = W_ef in m/s, the effective exhaust velocity, (4.66)</source>
        <translation>Specifický impuls I_sp = W_ef v m/s, tj. efektivní výtoková rychlost, (4.66)</translation>
    </message>
    <message>
        <source>specific impulse I_sp in metres per second</source>
        <translation>specifický impuls I_sp v metrech za sekundu</translation>
    </message>
    <message>
        <source>specific impulse I_sp in seconds</source>
        <translation>specifický impuls I_sp v sekundách</translation>
    </message>
    <message>
        <source>I_sp (s)</source>
        <translation>I_sp (s)</translation>
    </message>
    <message>
        <source>Specific impulse I_sp in seconds: I_sp [s] = I_sp [m/s] / g_0</source>
        <translation>Specifický impuls I_sp v sekundách: I_sp [s] = I_sp [m/s] / g_0</translation>
    </message>
    <message>
        <source>thrust F</source>
        <translation>tah F</translation>
    </message>
    <message>
        <source>F (N)</source>
        <translation>F (N)</translation>
    </message>
    <message>
        <source>Thrust F in N; with the mass flow it gives I_sp = F / ṁ_P, (4.65)</source>
        <translation>Tah F v N; spolu se spotřebou pohonných látek dává I_sp = F / ṁ_P, (4.65)</translation>
    </message>
    <message>
        <source>thrust F in newtons</source>
        <translation>tah F v newtonech</translation>
    </message>
    <message>
        <source>propellant mass flow ṁ_P</source>
        <translation>spotřeba pohonných látek ṁ_P</translation>
    </message>
    <message>
        <source>ṁ_P (kg/s)</source>
        <translation>ṁ_P (kg/s)</translation>
    </message>
    <message>
        <source>Propellant mass flow ṁ_P in kg/s; it gives the burn time t_f = m_P / ṁ_P, (4.99). Leave it empty for the ideal velocity only.</source>
        <translation>Spotřeba pohonných látek ṁ_P v kg/s; určuje dobu hoření t_f = m_P / ṁ_P, (4.99). Chcete-li jen ideální charakteristickou rychlost, ponechte pole prázdné.</translation>
    </message>
    <message>
        <source>propellant mass flow ṁ_P in kilograms per second</source>
        <translation>spotřeba pohonných látek ṁ_P v kilogramech za sekundu</translation>
    </message>
    <message>
        <source>drag coefficient C_D</source>
        <translation>součinitel odporu C_D</translation>
    </message>
    <message>
        <source>C_D</source>
        <translation>C_D</translation>
    </message>
    <message>
        <source>Drag coefficient C_D of the stage, dimensionless: the drag D = C_D · ½ ρ V² S, (4.28). With the reference area and the US 1976 atmosphere it slows the numerical flight; empty for no drag.</source>
        <translation>Součinitel odporu C_D stupně, bezrozměrný: odpor D = C_D · ½ ρ V² S, (4.28). S vztažnou plochou a standardní atmosférou USA 1976 brzdí numericky počítaný let; prázdné pole znamená let bez odporu.</translation>
    </message>
    <message>
        <source>reference area S</source>
        <translation>vztažná plocha S</translation>
    </message>
    <message>
        <source>S (m²)</source>
        <translation>S (m²)</translation>
    </message>
    <message>
        <source>Reference area S of the stage in m², the area C_D refers to (usually the cross-section), (4.28); empty for no drag</source>
        <translation>Vztažná plocha S stupně v m², k níž se vztahuje C_D (obvykle příčný průřez), (4.28); prázdné pole znamená let bez odporu</translation>
    </message>
    <message>
        <source>reference area S in square metres</source>
        <translation>vztažná plocha S ve čtverečních metrech</translation>
    </message>
    <message>
        <source>nozzle exit area S_e</source>
        <translation>plocha ústí trysky S_e</translation>
    </message>
    <message>
        <source>S_e (m²)</source>
        <translation>S_e (m²)</translation>
    </message>
    <message>
        <source>Nozzle exit area S_e of the stage in m²: with the US 1976 atmosphere the thrust grows with altitude, F = F_0 + S_e (p_0 − p_a), (4.23–4.25), and the thrust or I_sp given is the sea-level one; empty for a thrust that does not depend on altitude</source>
        <translation>Plocha ústí trysky S_e stupně v m²: se standardní atmosférou USA 1976 tah roste s výškou, F = F_0 + S_e (p_0 − p_a), (4.23–4.25), a zadaný tah či I_sp platí u hladiny moře; prázdné pole znamená tah nezávislý na výšce</translation>
    </message>
    <message>
        <source>nozzle exit area S_e in square metres</source>
        <translation>plocha ústí trysky S_e ve čtverečních metrech</translation>
    </message>
    <message>
        <source>induced-drag factor k</source>
        <translation>faktor indukovaného odporu k</translation>
    </message>
    <message>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <source>Induced-drag factor k of the stage&apos;s analytic polar C_D = C_D0 + k C_L², (4.35), 0 or more; the stage&apos;s C_D is then C_D0. Give k or C_L*, not both; empty for no polar.</source>
        <translation>Faktor indukovaného odporu k analytické poláry stupně C_D = C_D0 + k C_L², (4.35), 0 nebo více; C_D stupně je pak C_D0. Zadejte k nebo C_L*, ne obojí; prázdné pole: bez poláry.</translation>
    </message>
    <message>
        <source>lift coefficient of maximum C_L/C_D, C_L*</source>
        <translation>součinitel vztlaku maximální klouzavosti C_L*</translation>
    </message>
    <message>
        <source>C_L*</source>
        <translation>C_L*</translation>
    </message>
    <message>
        <source>Lift coefficient C_L* of maximum lift-to-drag ratio, greater than 0: the polar&apos;s k = C_D0 / C_L*², (4.38, 4.39). Give C_L* or k, not both; empty for no polar.</source>
        <translation>Součinitel vztlaku C_L* při maximální aerodynamické jemnosti, větší než 0: k poláry = C_D0 / C_L*², (4.38, 4.39). Zadejte C_L* nebo k, ne obojí; prázdné pole: bez poláry.</translation>
    </message>
    <message>
        <source>lift coefficient of maximum lift-to-drag ratio C_L*</source>
        <translation>součinitel vztlaku maximální aerodynamické jemnosti C_L*</translation>
    </message>
    <message>
        <source>lift-curve slope C_L^α</source>
        <translation>sklon vztlakové čáry C_L^α</translation>
    </message>
    <message>
        <source>C_L^α (1/rad)</source>
        <translation>C_L^α (1/rad)</translation>
    </message>
    <message>
        <source>Lift-curve slope C_L^α of the stage in 1/rad: C_L = C_L^α · α below Mach 5, and the lift L = C_L · ½ ρ V² S, (4.27). Needs k or C_L*; empty for no lift.</source>
        <translation>Sklon vztlakové čáry C_L^α stupně v 1/rad: C_L = C_L^α · α pod Machovým číslem 5 a vztlak L = C_L · ½ ρ V² S, (4.27). Vyžaduje k nebo C_L*; prázdné pole: bez vztlaku.</translation>
    </message>
    <message>
        <source>lift-curve slope C_L^α in 1/rad</source>
        <translation>sklon vztlakové čáry C_L^α v 1/rad</translation>
    </message>
    <message>
        <source>hypersonic lift constant A</source>
        <translation>hypersonická konstanta vztlaku A</translation>
    </message>
    <message>
        <source>A (M ≥ 5)</source>
        <translation>A (M ≥ 5)</translation>
    </message>
    <message>
        <source>Hypersonic lift constant A: from Mach 5 on, C_L = A sin²α cos²α, (4.45). Goes with B; empty for the polar at every speed.</source>
        <translation>Hypersonická konstanta vztlaku A: od Machova čísla 5 je C_L = A sin²α cos²α, (4.45). Zadává se spolu s B; prázdné pole: polára při všech rychlostech.</translation>
    </message>
    <message>
        <source>hypersonic drag constant B</source>
        <translation>hypersonická konstanta odporu B</translation>
    </message>
    <message>
        <source>B (M ≥ 5)</source>
        <translation>B (M ≥ 5)</translation>
    </message>
    <message>
        <source>Hypersonic drag constant B: from Mach 5 on, C_D = C_D0 + B |sin α|³, (4.46). Goes with A; empty for the polar at every speed.</source>
        <translation>Hypersonická konstanta odporu B: od Machova čísla 5 je C_D = C_D0 + B |sin α|³, (4.46). Zadává se spolu s A; prázdné pole: polára při všech rychlostech.</translation>
    </message>
    <message>
        <source>Stage %1: %2</source>
        <translation>%1. stupeň: %2</translation>
    </message>
    <message>
        <source>vacuum specific impulse I_sp,vac</source>
        <translation>měrný impulz ve vakuu I_sp,vac</translation>
    </message>
    <message>
        <source>I_sp,vac (m/s)</source>
        <translation>I_sp,vac (m/s)</translation>
    </message>
    <message>
        <source>Vacuum specific impulse I_sp,vac in m/s: with the nozzle exit area and the US 1976 atmosphere the thrust is F = I_sp,vac ṁ_P − p_a S_e, (4.18–4.25); in vacuum, and in the closed form, it is I_sp,vac ṁ_P</source>
        <translation>Měrný impulz ve vakuu I_sp,vac v m/s: s výstupní plochou trysky a atmosférou US 1976 je tah F = I_sp,vac ṁ_P − p_a S_e, (4.18–4.25); ve vakuu a v analytickém řešení je I_sp,vac ṁ_P</translation>
    </message>
    <message>
        <source>vacuum specific impulse in metres per second</source>
        <translation>měrný impulz ve vakuu v metrech za sekundu</translation>
    </message>
    <message>
        <source>vacuum specific impulse I_sp,vac in seconds</source>
        <translation>měrný impulz ve vakuu I_sp,vac v sekundách</translation>
    </message>
    <message>
        <source>I_sp,vac (s)</source>
        <translation>I_sp,vac (s)</translation>
    </message>
    <message>
        <source>Vacuum specific impulse I_sp,vac in seconds, I_sp,vac [s] = I_sp,vac [m/s] / g_0: with the nozzle exit area and the US 1976 atmosphere the thrust is F = I_sp,vac ṁ_P − p_a S_e, (4.18–4.25)</source>
        <translation>Měrný impulz ve vakuu I_sp,vac v sekundách, I_sp,vac [s] = I_sp,vac [m/s] / g_0: s výstupní plochou trysky a atmosférou US 1976 je tah F = I_sp,vac ṁ_P − p_a S_e, (4.18–4.25)</translation>
    </message>
    <message>
        <source>vacuum specific impulse in seconds</source>
        <translation>měrný impulz ve vakuu v sekundách</translation>
    </message>
    <message>
        <source>vacuum thrust F_vac</source>
        <translation>tah ve vakuu F_vac</translation>
    </message>
    <message>
        <source>F_vac (N)</source>
        <translation>F_vac (N)</translation>
    </message>
    <message>
        <source>Vacuum thrust F_vac in N; with the mass flow it gives I_sp,vac = F_vac / ṁ_P. With the nozzle exit area and the US 1976 atmosphere the thrust is F = F_vac − p_a S_e, (4.18–4.25)</source>
        <translation>Tah ve vakuu F_vac v N; s hmotnostním průtokem dává I_sp,vac = F_vac / ṁ_P. S výstupní plochou trysky a atmosférou US 1976 je tah F = F_vac − p_a S_e, (4.18–4.25)</translation>
    </message>
    <message>
        <source>vacuum thrust in newtons</source>
        <translation>tah ve vakuu v newtonech</translation>
    </message>
    <message>
        <source>coast before ignition t_c</source>
        <translation>let setrvačností před zapálením t_c</translation>
    </message>
    <message>
        <source>coast t_c (s)</source>
        <translation>prodleva t_c (s)</translation>
    </message>
    <message>
        <source>Coast before ignition t_c in s: after the stage below burns out and drops away, the rest of the vehicle coasts this long, (4.105–4.107), before this stage ignites; empty or 0 for an ignition at once. Not for the first stage.</source>
        <translation>Let setrvačností před zapálením t_c v s: po vyhoření a odhození stupně pod ním letí zbytek rakety tak dlouho setrvačností, (4.105–4.107), než se tento stupeň zapálí; prázdné nebo 0 pro okamžité zapálení. Ne u prvního stupně.</translation>
    </message>
    <message>
        <source>coast before ignition in seconds</source>
        <translation>let setrvačností před zapálením v sekundách</translation>
    </message>
</context>
<context>
    <name>Sweep</name>
    <message>
        <source>parameter</source>
        <translation>parametr</translation>
    </message>
    <message>
        <source>value</source>
        <translation>hodnota</translation>
    </message>
    <message>
        <source>error</source>
        <translation>chyba</translation>
    </message>
    <message>
        <source>--sweep: must be PATH=FROM:TO:N, not &apos;%1&apos;</source>
        <translation>--sweep: musí mít tvar CESTA=OD:DO:N, ne &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--sweep: FROM must be a number, not &apos;%1&apos;</source>
        <translation>--sweep: OD musí být číslo, ne &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--sweep: TO must be a number, not &apos;%1&apos;</source>
        <translation>--sweep: DO musí být číslo, ne &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--sweep: N must be a whole number from %1 to %2, not &apos;%3&apos;</source>
        <translation>--sweep: N musí být celé číslo od %1 do %2, ne &apos;%3&apos;</translation>
    </message>
    <message>
        <source>--sweep: FROM and TO must differ (both are %1)</source>
        <translation>--sweep: OD a DO se musí lišit (obě jsou %1)</translation>
    </message>
    <message>
        <source>%1 is not a number in this scenario&apos;s file</source>
        <translation>%1 není v souboru tohoto scénáře číslo</translation>
    </message>
    <message>
        <source>%1 is not a field of this scenario&apos;s file; its numbers are %2</source>
        <translation>%1 není pole souboru tohoto scénáře; jeho čísla jsou %2</translation>
    </message>
    <message>
        <source>payload mass</source>
        <translation>hmotnost užitečného zatížení</translation>
    </message>
    <message>
        <source>launch mass</source>
        <translation>vzletová hmotnost</translation>
    </message>
    <message>
        <source>standard gravity</source>
        <translation>tíhové zrychlení</translation>
    </message>
    <message>
        <source>Earth radius</source>
        <translation>poloměr Země</translation>
    </message>
    <message>
        <source>pitch-over time</source>
        <translation>čas manévru náklonu</translation>
    </message>
    <message>
        <source>flight-path angle after the pitch-over</source>
        <translation>úhel dráhy po manévru náklonu</translation>
    </message>
    <message>
        <source>duration of the pitch-over</source>
        <translation>doba manévru náklonu</translation>
    </message>
    <message>
        <source>angle of attack</source>
        <translation>úhel náběhu</translation>
    </message>
    <message>
        <source>latitude of the launch site</source>
        <translation>zeměpisná šířka místa startu</translation>
    </message>
    <message>
        <source>launch azimuth</source>
        <translation>azimut startu</translation>
    </message>
    <message>
        <source>%1 %2 [%3]</source>
        <translation>%1 %2 [%3]</translation>
    </message>
    <message>
        <source>stage %1: %2</source>
        <translation>%1. stupeň: %2</translation>
    </message>
    <message>
        <source>%1 (stage %2)</source>
        <translation>%1 (%2. stupeň)</translation>
    </message>
</context>
<context>
    <name>WorkedSolution</name>
    <message>
        <source>Given</source>
        <translation>Zadání</translation>
    </message>
    <message>
        <source>no gravity (g = 0): the ideal velocity only</source>
        <translation>bez gravitace (g = 0): jen ideální charakteristická rychlost</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>stupeň</translation>
    </message>
    <message>
        <source>Solution</source>
        <translation>Řešení</translation>
    </message>
    <message>
        <source>Propellant mass</source>
        <translation>Hmotnost pohonných látek</translation>
    </message>
    <message>
        <source>Burn time</source>
        <translation>Doba hoření</translation>
    </message>
    <message>
        <source>Burnout velocity</source>
        <translation>Finální rychlost</translation>
    </message>
    <message>
        <source>Ideal velocity (no losses)</source>
        <translation>Ideální charakteristická rychlost (bez ztrát)</translation>
    </message>
    <message>
        <source>Burnout mass</source>
        <translation>Finální hmotnost</translation>
    </message>
    <message>
        <source>Mass ratio</source>
        <translation>Hmotnostní číslo</translation>
    </message>
    <message>
        <source>Burnout altitude</source>
        <translation>Finální výška</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>V [m/s]</source>
        <translation>V [m/s]</translation>
    </message>
    <message>
        <source>h [m]</source>
        <translation>h [m]</translation>
    </message>
    <message>
        <source>Without gravity the rocket keeps its burnout velocity: there is no apogee.</source>
        <translation>Bez gravitace si raketa udrží finální rychlost, takže žádného dostupu nedosáhne.</translation>
    </message>
    <message>
        <source>check by the energy method (4.110):</source>
        <translation>kontrola energetickou metodou (4.110):</translation>
    </message>
    <message>
        <source>Apogee (absolute ceiling)</source>
        <translation>Absolutní dostup</translation>
    </message>
    <message>
        <source>Time of apogee</source>
        <translation>Čas dosažení dostupu</translation>
    </message>
    <message>
        <source>Payload of each sub-rocket: everything above its stage</source>
        <translation>Užitečné zatížení jednotlivých subraket: vše nad daným stupněm</translation>
    </message>
    <message>
        <source>check: μ&lt;sub&gt;i&lt;/sub&gt; = (1 + λ&lt;sub&gt;i&lt;/sub&gt;) / (ε&lt;sub&gt;i&lt;/sub&gt; + λ&lt;sub&gt;i&lt;/sub&gt;) (4.95)</source>
        <translation>kontrola: μ&lt;sub&gt;i&lt;/sub&gt; = (1 + λ&lt;sub&gt;i&lt;/sub&gt;) / (ε&lt;sub&gt;i&lt;/sub&gt; + λ&lt;sub&gt;i&lt;/sub&gt;) (4.95)</translation>
    </message>
    <message>
        <source>the gravity loss is ΔV − V&lt;sub&gt;f&lt;/sub&gt; = %1 (4.72)</source>
        <translation>gravitační ztráty jsou ΔV − V&lt;sub&gt;f&lt;/sub&gt; = %1 (4.72)</translation>
    </message>
    <message>
        <source>Ideal velocity of the stages together (no gravity, no drag)</source>
        <translation>Ideální charakteristická rychlost všech stupňů dohromady (bez gravitace a odporu)</translation>
    </message>
    <message>
        <source>The same masses as a single stage</source>
        <translation>Jednostupňová raketa týchž hmotností</translation>
    </message>
    <message>
        <source>Optimal split between the stages</source>
        <translation>Optimální rozdělení mezi stupně</translation>
    </message>
    <message>
        <source>Specific impulse of each stage</source>
        <translation>Specifický impuls jednotlivých stupňů</translation>
    </message>
    <message>
        <source>Burn time of each stage</source>
        <translation>Doba hoření jednotlivých stupňů</translation>
    </message>
    <message>
        <source>Velocity during the burn of stage %1</source>
        <translation>Rychlost během hoření %1. stupně</translation>
    </message>
    <message>
        <source>Burnout velocity of stage %1</source>
        <translation>Finální rychlost %1. stupně</translation>
    </message>
    <message>
        <source>Velocity during the powered flight</source>
        <translation>Rychlost v aktivní části letu</translation>
    </message>
    <message>
        <source>from the formulas above:</source>
        <translation>podle výše uvedených vztahů:</translation>
    </message>
    <message>
        <source>Altitude during the burn of stage %1</source>
        <translation>Výška během hoření %1. stupně</translation>
    </message>
    <message>
        <source>The term %1 is the height the stage gains from the velocity it starts with.</source>
        <translation>Člen %1 je výška, kterou stupeň získá díky své počáteční rychlosti.</translation>
    </message>
    <message>
        <source>Burnout altitude of stage %1</source>
        <translation>Finální výška %1. stupně</translation>
    </message>
    <message>
        <source>Altitude during the powered flight</source>
        <translation>Výška v aktivní části letu</translation>
    </message>
    <message>
        <source>At this height gravity is well below g&lt;sub&gt;0&lt;/sub&gt;; inverse-square gravity gives a more realistic apogee.</source>
        <translation>V této výšce je tíhové zrychlení výrazně menší než g&lt;sub&gt;0&lt;/sub&gt;; gravitace úměrná 1/r² dává realističtější dostup.</translation>
    </message>
    <message>
        <source>Coasting to the apogee</source>
        <translation>Pasivní let k dostupu</translation>
    </message>
    <message>
        <source>Textbook check</source>
        <translation>Kontrola s učebnicí</translation>
    </message>
    <message>
        <source>Every value the book prints, against the value computed here. A printed value agrees when it is within one unit of its last digit.</source>
        <translation>Všechny hodnoty uvedené v učebnici v porovnání s hodnotami vypočtenými zde. Uvedená hodnota souhlasí, liší-li se nejvýše o jednotku v posledním uvedeném místě.</translation>
    </message>
    <message>
        <source>step</source>
        <translation>krok</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation>veličina</translation>
    </message>
    <message>
        <source>symbol</source>
        <translation>symbol</translation>
    </message>
    <message>
        <source>equation</source>
        <translation>rovnice</translation>
    </message>
    <message>
        <source>printed</source>
        <translation>v učebnici</translation>
    </message>
    <message>
        <source>computed</source>
        <translation>vypočteno</translation>
    </message>
    <message>
        <source>agrees</source>
        <translation>souhlasí</translation>
    </message>
    <message>
        <source>✓ yes</source>
        <translation>✓ ano</translation>
    </message>
    <message>
        <source>✗ no</source>
        <translation>✗ ne</translation>
    </message>
    <message>
        <source>Not printed in the book, computed here</source>
        <translation>V učebnici neuvedeno, vypočteno zde</translation>
    </message>
    <message>
        <source>Worked solution</source>
        <translation>Postup řešení</translation>
    </message>
    <message>
        <source>Stale.</source>
        <translation>Neaktuální.</translation>
    </message>
    <message>
        <source>The input has errors; below is the solution of the last valid input.</source>
        <translation>Vstup obsahuje chyby; níže je řešení posledního platného vstupu.</translation>
    </message>
    <message>
        <source>The input has errors; there is nothing to solve yet.</source>
        <translation>Vstup obsahuje chyby; zatím není co řešit.</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Varování</translation>
    </message>
    <message>
        <source>Cannot write %1 as PDF.</source>
        <translation>%1 nelze zapsat jako PDF.</translation>
    </message>
    <message>
        <source>Velocity during the burn, 0 ≤ t ≤ t&lt;sub&gt;f&lt;/sub&gt;</source>
        <translation>Rychlost v aktivní části letu, 0 ≤ t ≤ t&lt;sub&gt;f&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Altitude during the burn, 0 ≤ t ≤ t&lt;sub&gt;f&lt;/sub&gt;</source>
        <translation>Výška v aktivní části letu, 0 ≤ t ≤ t&lt;sub&gt;f&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Velocity while coasting, t &amp;gt; t&lt;sub&gt;f&lt;/sub&gt;</source>
        <translation>Rychlost v pasivní části letu, t &amp;gt; t&lt;sub&gt;f&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Altitude while coasting, t &amp;gt; t&lt;sub&gt;f&lt;/sub&gt;</source>
        <translation>Výška v pasivní části letu, t &amp;gt; t&lt;sub&gt;f&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Launch and burnout mass of each sub-rocket, its mass ratio, payload ratio and structural ratio</source>
        <translation>Počáteční a finální hmotnost jednotlivých subraket, jejich hmotnostní, dopravní a konstrukční číslo</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 při %2</translation>
    </message>
    <message>
        <source>The steps below are the book&apos;s closed form: a vertical flight in constant gravity g&lt;sub&gt;0&lt;/sub&gt;, without air. This scenario has more (%1), which only the numerical trajectory (4.55, 4.56) takes into account; it gives %2. The report, the status bar and the charts of the flight show those.</source>
        <translation>Následující kroky jsou uzavřené řešení z knihy: svislý let v konstantním tíhovém zrychlení g&lt;sub&gt;0&lt;/sub&gt; bez atmosféry. Tento scénář obsahuje víc (%1), s čímž počítá jen numerická trajektorie (4.55, 4.56); ta dává %2. Tyto hodnoty ukazuje protokol, stavový řádek a grafy letu.</translation>
    </message>
    <message>
        <source>1. The same rocket as a single stage</source>
        <translation>1. Táž raketa jako jeden stupeň</translation>
    </message>
    <message>
        <source>Mass ratio from the payload fraction</source>
        <translation>Hmotnostní číslo z bezrozměrového užitečného zatížení</translation>
    </message>
    <message>
        <source>Final velocity in terms of ε and the payload fraction</source>
        <translation>Finální rychlost vyjádřená pomocí ε a bezrozměrového užitečného zatížení</translation>
    </message>
    <message>
        <source>Final velocity of the single stage</source>
        <translation>Finální rychlost jednoho stupně</translation>
    </message>
    <message>
        <source>Launch mass</source>
        <translation>Vzletová hmotnost</translation>
    </message>
    <message>
        <source>Empty mass and empty fraction</source>
        <translation>Prázdná hmotnost a bezrozměrová prázdná hmotnost</translation>
    </message>
    <message>
        <source>Propellant mass and propellant fraction</source>
        <translation>Hmotnost pohonných látek a jejich bezrozměrová hmotnost</translation>
    </message>
    <message>
        <source>Existence equation, a check of the masses</source>
        <translation>Rovnice existence jako kontrola hmotností</translation>
    </message>
    <message>
        <source>The masses of the rocket add up.</source>
        <translation>Bezrozměrové hmotnosti dávají dohromady 1: hmotnosti souhlasí.</translation>
    </message>
    <message>
        <source>The masses of the rocket do not add up.</source>
        <translation>Bezrozměrové hmotnosti nedávají dohromady 1: hmotnosti nesouhlasí.</translation>
    </message>
    <message numerus="yes">
        <source>2. The same masses in %n stages</source>
        <translation>
            <numerusform>2. Tytéž hmotnosti rozdělené do %n stupně</numerusform>
            <numerusform>2. Tytéž hmotnosti rozdělené do %n stupňů</numerusform>
            <numerusform>2. Tytéž hmotnosti rozdělené do %n stupňů</numerusform>
        </translation>
    </message>
    <message>
        <source>the scenario chooses %1; then %2</source>
        <translation>scénář volí %1; pak %2</translation>
    </message>
    <message>
        <source>Split of the stage mass</source>
        <translation>Rozdělení hmotnosti na stupně</translation>
    </message>
    <message>
        <source>Launch mass of each sub-rocket</source>
        <translation>Počáteční hmotnost každé subrakety</translation>
    </message>
    <message>
        <source>Empty mass of each stage</source>
        <translation>Prázdná hmotnost každého stupně</translation>
    </message>
    <message>
        <source>Propellant mass of each stage</source>
        <translation>Hmotnost pohonných látek každého stupně</translation>
    </message>
    <message>
        <source>Mass ratio and payload ratio of each sub-rocket</source>
        <translation>Hmotnostní číslo a dopravní číslo každé subrakety</translation>
    </message>
    <message numerus="yes">
        <source>Final velocity of the %n stages together</source>
        <translation>
            <numerusform>Finální rychlost %n stupně</numerusform>
            <numerusform>Finální rychlost %n stupňů dohromady</numerusform>
            <numerusform>Finální rychlost %n stupňů dohromady</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>One stage against %n stages</source>
        <translation>
            <numerusform>Jeden stupeň proti %n stupni</numerusform>
            <numerusform>Jeden stupeň proti %n stupňům</numerusform>
            <numerusform>Jeden stupeň proti %n stupňům</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The same masses in %n stages reach %1 % more.</source>
        <translation>
            <numerusform>Rozdělením týchž hmotností do %n stupně se dosáhne o %1 % vyšší rychlosti.</numerusform>
            <numerusform>Rozdělením týchž hmotností do %n stupňů se dosáhne o %1 % vyšší rychlosti.</numerusform>
            <numerusform>Rozdělením týchž hmotností do %n stupňů se dosáhne o %1 % vyšší rychlosti.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The same masses in %n stages reach %1 % less.</source>
        <translation>
            <numerusform>Rozdělením týchž hmotností do %n stupně se dosáhne o %1 % nižší rychlosti.</numerusform>
            <numerusform>Rozdělením týchž hmotností do %n stupňů se dosáhne o %1 % nižší rychlosti.</numerusform>
            <numerusform>Rozdělením týchž hmotností do %n stupňů se dosáhne o %1 % nižší rychlosti.</numerusform>
        </translation>
    </message>
    <message>
        <source>the split of the same stage mass that maximises %1 (Lagrange multipliers):</source>
        <translation>rozdělení téže hmotnosti stupňů, které maximalizuje %1 (Lagrangeovy multiplikátory):</translation>
    </message>
    <message>
        <source>Ideal velocity in terms of ε and the payload fraction</source>
        <translation>Ideální rychlost vyjádřená pomocí ε a bezrozměrového užitečného zatížení</translation>
    </message>
    <message>
        <source>Ideal velocity of the single stage</source>
        <translation>Ideální rychlost jednoho stupně</translation>
    </message>
    <message numerus="yes">
        <source>Ideal velocity of the %n stages together</source>
        <translation>
            <numerusform>Ideální rychlost %n stupně</numerusform>
            <numerusform>Ideální rychlost %n stupňů dohromady</numerusform>
            <numerusform>Ideální rychlost %n stupňů dohromady</numerusform>
        </translation>
    </message>
    <message>
        <source>Orbit at burnout (beyond the chapter)</source>
        <translation>Dráha po dohoření (nad rámec kapitoly)</translation>
    </message>
    <message>
        <source>Gravitational parameter</source>
        <translation>Gravitační parametr</translation>
    </message>
    <message>
        <source>Velocity in space: the Earth&apos;s rotation added</source>
        <translation>Rychlost v prostoru: se započtením rotace Země</translation>
    </message>
    <message>
        <source>Circular velocity at the burnout altitude</source>
        <translation>Kruhová rychlost ve výšce dohoření</translation>
    </message>
    <message>
        <source>Specific energy and angular momentum</source>
        <translation>Měrná energie a měrný moment hybnosti</translation>
    </message>
    <message>
        <source>Eccentricity and perigee</source>
        <translation>Excentricita a perigeum</translation>
    </message>
    <message>
        <source>Semi-major axis, apogee and period</source>
        <translation>Velká poloosa, apogeum a oběžná doba</translation>
    </message>
    <message>
        <source>E ≥ 0: the vehicle escapes the Earth.</source>
        <translation>E ≥ 0: těleso unikne ze Země.</translation>
    </message>
    <message>
        <source>The perigee is above %1 km: the vehicle reaches orbit.</source>
        <translation>Perigeum je nad %1 km: těleso dosáhne oběžné dráhy.</translation>
    </message>
    <message>
        <source>The perigee is below %1 km: the vehicle does not reach orbit; it has %2 % of the circular velocity.</source>
        <translation>Perigeum je pod %1 km: těleso nedosáhne oběžné dráhy; má %2 % kruhové rychlosti.</translation>
    </message>
    <message>
        <source>From the numerical flight&apos;s final burnout, the vehicle would coast on a Kepler orbit about the Earth&apos;s centre in the inverse-square gravity of (4.57). Below, GM is the Earth&apos;s gravitational parameter (μ is the mass ratio), E the specific energy (not the structural ratio ε) and H the angular momentum per unit mass.</source>
        <translation>Od posledního dohoření numerického letu by se těleso pohybovalo bez tahu po Keplerově dráze kolem středu Země v gravitaci úměrné 1/r² podle (4.57). Níže je GM gravitační parametr Země (μ je hmotnostní číslo), E měrná energie (nikoli konstrukční číslo ε) a H moment hybnosti na jednotku hmotnosti.</translation>
    </message>
    <message>
        <source>The numerical flight is computed over an Earth that does not turn, and it comes down at t = %1: the Earth&apos;s rotation, added only here, is what keeps the vehicle in orbit.</source>
        <translation>Numerický let se počítá nad Zemí, která se neotáčí, a dopadne v čase t = %1: na oběžné dráze raketu udrží rotace Země, přičtená jen zde.</translation>
    </message>
    <message>
        <source>Coast before the ignition of stage %1</source>
        <translation>Let setrvačností před zapálením %1. stupně</translation>
    </message>
    <message>
        <source>Altitude at the ignition of stage %1</source>
        <translation>Výška při zapálení %1. stupně</translation>
    </message>
    <message>
        <source>Stage %1 burns out at t = %2; the rest of the vehicle coasts %3 = %4 before stage %5 ignites, at %6 = %2 + %4 = &lt;b&gt;%7&lt;/b&gt;:</source>
        <translation>%1. stupeň dohoří v čase t = %2; zbytek rakety letí setrvačností %3 = %4, než se %5. stupeň zapálí v čase %6 = %2 + %4 = &lt;b&gt;%7&lt;/b&gt;:</translation>
    </message>
    <message>
        <source>stage %1 after %2</source>
        <translation>%1. stupeň po %2</translation>
    </message>
    <message>
        <source>Coasts before ignition: %1.</source>
        <translation>Let setrvačností před zapálením: %1.</translation>
    </message>
    <message>
        <source>Stages whose I_sp and F are vacuum figures (I_sp,vac, F_vac): %1. The closed form, without air, uses them as they are; in the air the numerical flight takes p_a S_e off the thrust.</source>
        <translation>Stupně, jejichž I_sp a F jsou hodnoty ve vakuu (I_sp,vac, F_vac): %1. Analytické řešení bez vzduchu je použije tak, jak jsou; ve vzduchu numerický let odečte od tahu p_a S_e.</translation>
    </message>
</context>
<context>
    <name>ascent::ui::AerodynamicsChart</name>
    <message>
        <source>C_D = %1, C_L = %2</source>
        <translation>C_D = %1, C_L = %2</translation>
    </message>
    <message>
        <source>C_L/C_D = %1 at C_L = %2</source>
        <translation>C_L/C_D = %1 při C_L = %2</translation>
    </message>
    <message>
        <source>C_L* = √(C_D0/k) = %1, C_D* = 2 C_D0 = %2 (4.38, 4.41)</source>
        <translation>C_L* = √(C_D0/k) = %1, C_D* = 2 C_D0 = %2 (4.38, 4.41)</translation>
    </message>
    <message>
        <source>(C_L/C_D)max = C_L*/(2 C_D0) = %1 (4.43)</source>
        <translation>(C_L/C_D)max = C_L*/(2 C_D0) = %1 (4.43)</translation>
    </message>
    <message>
        <source>C_D0 = %1</source>
        <translation>C_D0 = %1</translation>
    </message>
    <message>
        <source>Analytic polar C_D = C_D0 + k C_L² (4.35) with C_D0 = %1, k = %2, and C_L/C_D (4.36)</source>
        <translation>Analytická polára C_D = C_D0 + k C_L² (4.35) pro C_D0 = %1, k = %2 a aerodynamická jemnost C_L/C_D (4.36)</translation>
    </message>
    <message>
        <source> — C_D0 and k must be numbers greater than zero</source>
        <translation> — C_D0 a k musí být čísla větší než nula</translation>
    </message>
    <message>
        <source>drag coefficient C_D</source>
        <translation>součinitel odporu C_D</translation>
    </message>
    <message>
        <source>lift coefficient C_L</source>
        <translation>součinitel vztlaku C_L</translation>
    </message>
    <message>
        <source>lift-to-drag ratio C_L/C_D</source>
        <translation>aerodynamická jemnost C_L/C_D</translation>
    </message>
    <message>
        <source>polar C_D(C_L) (4.35)</source>
        <translation>polára C_D(C_L) (4.35)</translation>
    </message>
    <message>
        <source>C_L/C_D (4.36)</source>
        <translation>C_L/C_D (4.36)</translation>
    </message>
    <message>
        <source>tangent from the origin, slope (C_L/C_D)max</source>
        <translation>tečna z počátku se směrnicí (C_L/C_D)max</translation>
    </message>
    <message>
        <source>C_L = C_L*</source>
        <translation>C_L = C_L*</translation>
    </message>
    <message>
        <source>optimum C_L*, C_D* (4.38, 4.41)</source>
        <translation>optimum C_L*, C_D* (4.38, 4.41)</translation>
    </message>
    <message>
        <source>(C_L/C_D)max (4.43)</source>
        <translation>(C_L/C_D)max (4.43)</translation>
    </message>
    <message>
        <source>zero-lift drag C_D0</source>
        <translation>odpor při nulovém vztlaku C_D0</translation>
    </message>
    <message>
        <source>Zero-lift drag C_&amp;D0</source>
        <translation>Odpor při nulovém vztlaku C_&amp;D0</translation>
    </message>
    <message>
        <source>Induced-drag factor &amp;k</source>
        <translation>Součinitel indukovaného odporu &amp;k</translation>
    </message>
    <message>
        <source>Zero-lift drag coefficient C_D0</source>
        <translation>Součinitel odporu při nulovém vztlaku C_D0</translation>
    </message>
    <message>
        <source>Induced-drag factor k</source>
        <translation>Součinitel indukovaného odporu k</translation>
    </message>
    <message>
        <source>Induced-drag factor k of the analytic polar C_D = C_D0 + k C_L², greater than 0, (4.35, 4.39)</source>
        <translation>Součinitel indukovaného odporu k analytické poláry C_D = C_D0 + k C_L², větší než 0, (4.35, 4.39)</translation>
    </message>
    <message>
        <source> — the polar of stage %1</source>
        <translation> — polára %1. stupně</translation>
    </message>
    <message>
        <source>Zero-lift drag coefficient C_D0 of the analytic polar, greater than 0, (4.35); taken from the lowest stage with induced_drag_factor or optimal_lift_coefficient, and typed here to explore</source>
        <translation>Součinitel odporu při nulovém vztlaku C_D0 analytické poláry, větší než 0, (4.35); převzatý z nejnižšího stupně s klíčem induced_drag_factor nebo optimal_lift_coefficient, zde jej lze přepsat a zkoušet</translation>
    </message>
    <message>
        <source>hypersonic polar C_D0 + k |C_L|^n, n = %1 (4.44)</source>
        <translation>hypersonická polára C_D0 + k |C_L|^n, n = %1 (4.44)</translation>
    </message>
    <message>
        <source>C_D hypersonic (4.44)</source>
        <translation>C_D hypersonický (4.44)</translation>
    </message>
    <message>
        <source>a demonstration: the scenario has no polar of its own</source>
        <translation>ukázka: scénář nemá vlastní poláru</translation>
    </message>
</context>
<context>
    <name>ascent::ui::CompareView</name>
    <message>
        <source>Double-click to rename; the box shows or hides the run on the charts</source>
        <translation>Dvojklikem přejmenujete; políčko běh v grafech zobrazí nebo skryje</translation>
    </message>
    <message>
        <source>current scenario</source>
        <translation>aktuální scénář</translation>
    </message>
    <message>
        <source>numbers from</source>
        <translation>čísla z</translation>
    </message>
    <message>
        <source>error</source>
        <translation>chyba</translation>
    </message>
    <message>
        <source>does not apply to this run</source>
        <translation>pro tento běh neplatí</translation>
    </message>
    <message>
        <source>in brackets: the difference to the current scenario</source>
        <translation>v závorce: rozdíl proti aktuálnímu scénáři</translation>
    </message>
    <message>
        <source>CSV for a spreadsheet, numbers as this language writes them (*.csv)</source>
        <translation>CSV pro tabulkový procesor, čísla zapsaná jako v tomto jazyce (*.csv)</translation>
    </message>
    <message>
        <source>Export the Comparison</source>
        <translation>Export porovnání</translation>
    </message>
    <message>
        <source>CSV data for scripts (*.csv)</source>
        <translation>Data CSV pro skripty (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export se nezdařil</translation>
    </message>
    <message>
        <source>&amp;Make Current</source>
        <translation>&amp;Nastavit jako scénář</translation>
    </message>
    <message>
        <source>Makes the chosen run the scenario again (one undo step); it stays pinned</source>
        <translation>Vybraný běh se znovu stane scénářem (jeden krok zpět); zůstane připnutý</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>Odst&amp;ranit</translation>
    </message>
    <message>
        <source>Remove A&amp;ll</source>
        <translation>Odstranit &amp;vše</translation>
    </message>
    <message>
        <source>Export CS&amp;V…</source>
        <translation>Exportovat CS&amp;V…</translation>
    </message>
    <message>
        <source>Pinned runs:</source>
        <translation>Připnuté běhy:</translation>
    </message>
    <message>
        <source>Pinned runs</source>
        <translation>Připnuté běhy</translation>
    </message>
    <message>
        <source>Comparison of the results</source>
        <translation>Porovnání výsledků</translation>
    </message>
    <message>
        <source>Pin the current scenario (Pin Run, %2) to keep it as a reference: change the scenario, and every chart draws the pinned runs beside it, dashed, and this table compares their results. Up to %1 runs; they are saved with the file.</source>
        <translation>Připněte aktuální scénář (Připnout běh, %2) a ponechte si ho pro srovnání: když pak scénář změníte, každý graf vykreslí připnuté běhy čárkovaně vedle něj a tato tabulka porovná jejich výsledky. Nejvýše %1 běhů; ukládají se se souborem.</translation>
    </message>
    <message>
        <source>quantity; (run − current)</source>
        <translation>veličina; (běh − aktuální)</translation>
    </message>
</context>
<context>
    <name>ascent::ui::FlightConditionsChart</name>
    <message>
        <source>t = %1 s, q = %2 kPa</source>
        <translation>t = %1 s, q = %2 kPa</translation>
    </message>
    <message>
        <source>t = %1 s, M = %2</source>
        <translation>t = %1 s, M = %2</translation>
    </message>
    <message>
        <source>t = %1 s, γ = %2°</source>
        <translation>t = %1 s, γ = %2°</translation>
    </message>
    <message>
        <source>q_max = %1 kPa at t = %2 s, h = %3 km</source>
        <translation>q_max = %1 kPa při t = %2 s, h = %3 km</translation>
    </message>
    <message>
        <source>on the way down: q_max = %1 kPa at h = %2 km</source>
        <translation>při sestupu: q_max = %1 kPa ve výšce h = %2 km</translation>
    </message>
    <message>
        <source>Dynamic pressure, Mach number and flight-path angle: %1</source>
        <translation>Dynamický tlak, Machovo číslo a sklon dráhy letu: %1</translation>
    </message>
    <message>
        <source>No atmosphere model and a vertical flight: no dynamic pressure, no Mach number, γ = 90°</source>
        <translation>Bez modelu atmosféry a při vertikálním letu: žádný dynamický tlak, žádné Machovo číslo, γ = 90°</translation>
    </message>
    <message>
        <source>Flight-path angle γ(t) (4.56); without an atmosphere model there is no q and no Mach number</source>
        <translation>Sklon dráhy letu γ(t) (4.56); bez modelu atmosféry není dynamický tlak q ani Machovo číslo</translation>
    </message>
    <message>
        <source>Dynamic pressure q = ½ ρ V² and Mach number M (4.30); vertical flight, γ = 90°</source>
        <translation>Dynamický tlak q = ½ ρ V² a Machovo číslo M (4.30); vertikální let, γ = 90°</translation>
    </message>
    <message>
        <source>Dynamic pressure q = ½ ρ V², Mach number M (4.30) and flight-path angle γ (4.56)</source>
        <translation>Dynamický tlak q = ½ ρ V², Machovo číslo M (4.30) a sklon dráhy letu γ (4.56)</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>čas t [s]</translation>
    </message>
    <message>
        <source>dynamic pressure q [kPa]</source>
        <translation>dynamický tlak q [kPa]</translation>
    </message>
    <message>
        <source>Mach number M</source>
        <translation>Machovo číslo M</translation>
    </message>
    <message>
        <source>flight-path angle γ [°]</source>
        <translation>sklon dráhy letu γ [°]</translation>
    </message>
    <message>
        <source>dynamic pressure q</source>
        <translation>dynamický tlak q</translation>
    </message>
    <message>
        <source>flight-path angle γ</source>
        <translation>sklon dráhy letu γ</translation>
    </message>
    <message>
        <source>maximum dynamic pressure q_max</source>
        <translation>maximální dynamický tlak q_max</translation>
    </message>
    <message>
        <source>t = %1 s, L = %2 kN</source>
        <translation>t = %1 s, L = %2 kN</translation>
    </message>
    <message>
        <source>Dynamic pressure q = ½ ρ V², Mach number M (4.30), flight-path angle γ (4.56) and lift L (4.27) at α = %1°</source>
        <translation>Dynamický tlak q = ½ ρ V², Machovo číslo M (4.30), sklon dráhy letu γ (4.56) a vztlak L (4.27) při α = %1°</translation>
    </message>
    <message>
        <source>lift L [kN]</source>
        <translation>vztlak L [kN]</translation>
    </message>
    <message>
        <source>lift L (4.27)</source>
        <translation>vztlak L (4.27)</translation>
    </message>
    <message>
        <source>dynamic pressure q [MPa]</source>
        <translation>dynamický tlak q [MPa]</translation>
    </message>
</context>
<context>
    <name>ascent::ui::FlightHistoryChart</name>
    <message>
        <source>t = %1 s, V = %2 m/s</source>
        <translation>t = %1 s, V = %2 m/s</translation>
    </message>
    <message>
        <source>t = %1 s, h = %2 km</source>
        <translation>t = %1 s, h = %2 km</translation>
    </message>
    <message>
        <source>t_f%1 = %2 s, V_f%1 = %3 m/s</source>
        <translation>t_f%1 = %2 s, V_f%1 = %3 m/s</translation>
    </message>
    <message>
        <source>closed form: V_f = %1 m/s</source>
        <translation>analyticky: V_f = %1 m/s</translation>
    </message>
    <message>
        <source>h_max = %1 km at t = %2 s</source>
        <translation>h_max = %1 km při t = %2 s</translation>
    </message>
    <message>
        <source>closed form: h_max = %1 km</source>
        <translation>analyticky: h_max = %1 km</translation>
    </message>
    <message>
        <source>t [s], numerical</source>
        <translation>t [s], numericky</translation>
    </message>
    <message>
        <source>V [m/s], numerical</source>
        <translation>V [m/s], numericky</translation>
    </message>
    <message>
        <source>h [m], numerical</source>
        <translation>h [m], numericky</translation>
    </message>
    <message>
        <source>t [s], closed form</source>
        <translation>t [s], analyticky</translation>
    </message>
    <message>
        <source>V [m/s], closed form</source>
        <translation>V [m/s], analyticky</translation>
    </message>
    <message>
        <source>h [m], closed form</source>
        <translation>h [m], analyticky</translation>
    </message>
    <message>
        <source>Velocity and altitude: %1</source>
        <translation>Rychlost a výška: %1</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t), closed form only: %1</source>
        <translation>Rychlost V(t) a výška h(t), jen analyticky: %1</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t): numerical (solid) and closed form (dashed)</source>
        <translation>Rychlost V(t) a výška h(t): numericky (plně) a analyticky (čárkovaně)</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>čas t [s]</translation>
    </message>
    <message>
        <source>velocity V [m/s]</source>
        <translation>rychlost V [m/s]</translation>
    </message>
    <message>
        <source>altitude h [km]</source>
        <translation>výška h [km]</translation>
    </message>
    <message>
        <source>V, numerical</source>
        <translation>V, numericky</translation>
    </message>
    <message>
        <source>h, numerical</source>
        <translation>h, numericky</translation>
    </message>
    <message>
        <source>V, closed form</source>
        <translation>V, analyticky</translation>
    </message>
    <message>
        <source>h, closed form</source>
        <translation>h, analyticky</translation>
    </message>
    <message>
        <source>burnout</source>
        <translation>dohoření</translation>
    </message>
    <message>
        <source>burnout, closed form</source>
        <translation>dohoření, analyticky</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>absolutní dostup h_max</translation>
    </message>
    <message>
        <source>apogee, closed form</source>
        <translation>dostup, analyticky</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t): numerical (solid), closed form (light, dashed) and the runs drawn beside it (their colours, see the legend)</source>
        <translation>Rychlost V(t) a výška h(t): numericky (plně), analyticky (světle, čárkovaně) a běhy vykreslené vedle (svými barvami, viz legenda)</translation>
    </message>
</context>
<context>
    <name>ascent::ui::FlowRegimeChart</name>
    <message>
        <source>t = %1 s: %2</source>
        <translation>t = %1 s: %2</translation>
    </message>
    <message>
        <source>burnout %1</source>
        <translation>dohoření %1. stupně</translation>
    </message>
    <message>
        <source>burnout</source>
        <translation>dohoření</translation>
    </message>
    <message>
        <source>apogee</source>
        <translation>dostup</translation>
    </message>
    <message>
        <source>pitch-over</source>
        <translation>manévr náklonu</translation>
    </message>
    <message>
        <source>not defined: no atmosphere model</source>
        <translation>nedefinováno: bez modelu atmosféry</translation>
    </message>
    <message>
        <source>not defined: at rest, no air model or no reference area S</source>
        <translation>nedefinováno: v klidu, bez modelu atmosféry nebo bez vztažné plochy S</translation>
    </message>
    <message>
        <source>incompressible, M &lt; 0.5</source>
        <translation>nestlačitelné proudění, M &lt; 0,5</translation>
    </message>
    <message>
        <source>subsonic, 0.5 ≤ M &lt; 0.8</source>
        <translation>podzvukové, 0,5 ≤ M &lt; 0,8</translation>
    </message>
    <message>
        <source>transonic, 0.8 ≤ M &lt; 1.2</source>
        <translation>transsonické, 0,8 ≤ M &lt; 1,2</translation>
    </message>
    <message>
        <source>supersonic, 1.2 ≤ M &lt; 5</source>
        <translation>nadzvukové, 1,2 ≤ M &lt; 5</translation>
    </message>
    <message>
        <source>hypersonic, M ≥ 5</source>
        <translation>hypersonické, M ≥ 5</translation>
    </message>
    <message>
        <source>continuum, Kn_δ ≤ 0.01</source>
        <translation>kontinuum, Kn_δ ≤ 0,01</translation>
    </message>
    <message>
        <source>slip flow, 0.01 &lt; Kn_δ ≤ 1</source>
        <translation>skluzové proudění, 0,01 &lt; Kn_δ ≤ 1</translation>
    </message>
    <message>
        <source>free molecular flow, Kn_δ &gt; 1</source>
        <translation>volné molekulární proudění, Kn_δ &gt; 1</translation>
    </message>
    <message>
        <source>Speed band and flow regime: %1</source>
        <translation>Rychlostní oblast a režim proudění: %1</translation>
    </message>
    <message>
        <source>Speed band and flow regime: they need the US 1976 atmosphere model</source>
        <translation>Rychlostní oblast a režim proudění: potřebují model standardní atmosféry USA 1976</translation>
    </message>
    <message>
        <source>Speed band by M (4.30) and flow regime by Kn_δ (4.34) along the flight</source>
        <translation>Rychlostní oblast podle M (4.30) a režim proudění podle Kn_δ (4.34) během letu</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>čas t [s]</translation>
    </message>
    <message>
        <source>flow regime</source>
        <translation>režim proudění</translation>
    </message>
    <message>
        <source>speed band</source>
        <translation>rychlostní oblast</translation>
    </message>
    <message>
        <source>not defined</source>
        <translation>nedefinováno</translation>
    </message>
    <message>
        <source>speed band (0 incompressible, 1 subsonic, 2 transonic, 3 supersonic, 4 hypersonic)</source>
        <translation>rychlostní oblast (0 nestlačitelné, 1 podzvukové, 2 transsonické, 3 nadzvukové, 4 hypersonické)</translation>
    </message>
    <message>
        <source>flow regime (0 continuum, 1 slip, 2 molecular)</source>
        <translation>režim proudění (0 kontinuum, 1 skluzové, 2 molekulární)</translation>
    </message>
    <message>
        <source>events: %1</source>
        <translation>události: %1</translation>
    </message>
</context>
<context>
    <name>ascent::ui::LossesChart</name>
    <message>
        <source>%1, %2: %3 m/s</source>
        <translation>%1, %2: %3 m/s</translation>
    </message>
    <message>
        <source>bar (1 ideal ΔV, 2 gravity ΔV_G, 3 drag ΔV_D, 4 steering ΔV_C, 5 burnout V_f)</source>
        <translation>sloupec (1 ideální ΔV, 2 gravitační ΔV_G, 3 aerodynamické ΔV_D, 4 řízením ΔV_C, 5 finální V_f)</translation>
    </message>
    <message>
        <source>numerical [m/s]</source>
        <translation>numericky [m/s]</translation>
    </message>
    <message>
        <source>closed form [m/s]</source>
        <translation>analyticky [m/s]</translation>
    </message>
    <message>
        <source>Velocity losses of the closed form only; %1</source>
        <translation>Ztráty rychlosti jen z analytického řešení; %1</translation>
    </message>
    <message>
        <source>Velocity losses: %1</source>
        <translation>Ztráty rychlosti: %1</translation>
    </message>
    <message>
        <source>Velocity losses: the flight ended before the final burnout</source>
        <translation>Ztráty rychlosti: let skončil před dohořením posledního stupně</translation>
    </message>
    <message>
        <source>Velocity losses: ideal ΔV − (ΔV_G + ΔV_D + ΔV_C) = V_f (4.70–4.72)</source>
        <translation>Ztráty rychlosti: ideální ΔV − (ΔV_G + ΔV_D + ΔV_C) = V_f (4.70–4.72)</translation>
    </message>
    <message>
        <source>burnout velocity V_f</source>
        <translation>finální rychlost V_f</translation>
    </message>
    <message>
        <source>steering loss ΔV_C</source>
        <translation>ztráty řízením ΔV_C</translation>
    </message>
    <message>
        <source>drag loss ΔV_D</source>
        <translation>aerodynamické ztráty ΔV_D</translation>
    </message>
    <message>
        <source>gravity loss ΔV_G</source>
        <translation>gravitační ztráty ΔV_G</translation>
    </message>
    <message>
        <source>ideal velocity ΔV</source>
        <translation>ideální charakteristická rychlost ΔV</translation>
    </message>
    <message>
        <source>velocity [m/s]</source>
        <translation>rychlost [m/s]</translation>
    </message>
    <message>
        <source>numerical (4.55, 4.56)</source>
        <translation>numericky (4.55, 4.56)</translation>
    </message>
    <message>
        <source>closed form: vertical, no air (4.96–4.110)</source>
        <translation>analyticky: vertikální let bez atmosféry (4.96–4.110)</translation>
    </message>
    <message>
        <source>; the numerical ideal ΔV includes %1 m/s of pressure thrust (4.25)</source>
        <translation>; numerické ideální ΔV zahrnuje %1 m/s z tlakového tahu (4.25)</translation>
    </message>
    <message>
        <source>%1 m/s</source>
        <translation>%1 m/s</translation>
    </message>
</context>
<context>
    <name>ascent::ui::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Otevřít ne&amp;dávné</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>Úp&amp;ravy</translation>
    </message>
    <message>
        <source>E&amp;xamples</source>
        <translation>Pří&amp;klady</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Zobrazení</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Jazyk</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Nápověda</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Nový</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Otevřít…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Uložit</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Uložit j&amp;ako…</translation>
    </message>
    <message>
        <source>&amp;Export Chart…</source>
        <translation>&amp;Exportovat graf…</translation>
    </message>
    <message>
        <source>Export A&amp;ll…</source>
        <translation>Exportovat &amp;vše…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>U&amp;končit</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Zpět</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>Z&amp;novu</translation>
    </message>
    <message>
        <source>&amp;Reset Zoom</source>
        <translation>&amp;Původní zvětšení</translation>
    </message>
    <message>
        <source>&amp;Equations of the Chapter</source>
        <translation>&amp;Rovnice kapitoly</translation>
    </message>
    <message>
        <source>&amp;About Ascent</source>
        <translation>&amp;O aplikaci Ascent</translation>
    </message>
    <message>
        <source>Worked solution</source>
        <translation>Postup řešení</translation>
    </message>
    <message>
        <source>ΔV = %1 m/s</source>
        <translation>ΔV = %1 m/s</translation>
    </message>
    <message>
        <source>, h_max = %1 km</source>
        <translation>, h_max = %1 km</translation>
    </message>
    <message>
        <source>input has an error</source>
        <translation>vstup obsahuje chybu</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Bez názvu</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Neuložené změny</translation>
    </message>
    <message>
        <source>The scenario has changed. Save the changes?</source>
        <translation>Scénář byl změněn. Uložit změny?</translation>
    </message>
    <message>
        <source>Open Scenario</source>
        <translation>Otevřít scénář</translation>
    </message>
    <message>
        <source>Cannot open the scenario</source>
        <translation>Scénář nelze otevřít</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Otevřeno: %1</translation>
    </message>
    <message>
        <source>Cannot save the scenario</source>
        <translation>Scénář nelze uložit</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Uloženo: %1</translation>
    </message>
    <message>
        <source>Save Scenario</source>
        <translation>Uložit scénář</translation>
    </message>
    <message>
        <source>Export Size</source>
        <translation>Velikost exportu</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Width in pixels</source>
        <translation>Šířka v pixelech</translation>
    </message>
    <message>
        <source>Height in pixels</source>
        <translation>Výška v pixelech</translation>
    </message>
    <message>
        <source>&amp;Width:</source>
        <translation>Šíř&amp;ka:</translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation>&amp;Výška:</translation>
    </message>
    <message>
        <source>Export Worked Solution</source>
        <translation>Exportovat postup řešení</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export se nezdařil</translation>
    </message>
    <message>
        <source>Export Chart</source>
        <translation>Exportovat graf</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exportováno: %1</translation>
    </message>
    <message>
        <source>Export All into Folder</source>
        <translation>Exportovat vše do složky</translation>
    </message>
    <message>
        <source>The input has an error; correct it first.</source>
        <translation>Vstup obsahuje chybu; nejprve ji opravte.</translation>
    </message>
    <message>
        <source>Exported every chart and the report into %1</source>
        <translation>Všechny grafy a protokol byly exportovány do %1</translation>
    </message>
    <message>
        <source>Equations of the chapter</source>
        <translation>Rovnice kapitoly</translation>
    </message>
    <message>
        <source>About Ascent</source>
        <translation>O aplikaci Ascent</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Ascent %1&lt;/h3&gt;&lt;p&gt;A calculator and plotter for the dynamics of rocket flight: mass budget, Tsiolkovsky&apos;s equation, vertical ascent, staging.&lt;/p&gt;&lt;p&gt;It accompanies chapter 4 of the Czech university textbook on space-flight mechanics, &quot;Active motion of space bodies. Dynamics of rocket motion&quot;, and uses its symbols and equation numbers.&lt;/p&gt;&lt;p&gt;License: GPL-3.0-or-later.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Ascent %1&lt;/h3&gt;&lt;p&gt;Výpočty a grafy dynamiky letu rakety: hmotnostní struktura, Ciolkovského rovnice, vertikální vzlet, vícestupňové rakety.&lt;/p&gt;&lt;p&gt;Doprovází 4. kapitolu české vysokoškolské učebnice mechaniky kosmického letu „Aktivní pohyb kosmických těles. Dynamika pohybu rakety“ a používá její symboly a čísla rovnic.&lt;/p&gt;&lt;p&gt;Licence: GPL-3.0-or-later.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Ascent scenarios (*.ascent.json *.json);;All files (*)</source>
        <translation>Scénáře Ascent (*.ascent.json *.json);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Ascent scenarios (*.ascent.json);;JSON files (*.json)</source>
        <translation>Scénáře Ascent (*.ascent.json);;Soubory JSON (*.json)</translation>
    </message>
    <message>
        <source>Curves of &amp;Fig. 4-11…</source>
        <translation>&amp;Křivky obr. 4-11…</translation>
    </message>
    <message>
        <source>Chart. Plus and minus zoom, the arrow keys pan, Home resets.</source>
        <translation>Graf. Plus a minus mění měřítko, šipky posouvají, Home obnoví pohled.</translation>
    </message>
    <message>
        <source>Solution</source>
        <comment>tab</comment>
        <translation>Řešení</translation>
    </message>
    <message>
        <source> (numerical flight)</source>
        <translation> (numerický let)</translation>
    </message>
    <message>
        <source>&amp;Export Worked Solution…</source>
        <translation>&amp;Exportovat řešení…</translation>
    </message>
    <message>
        <source>&amp;Copy Worked Solution</source>
        <translation>&amp;Kopírovat řešení</translation>
    </message>
    <message>
        <source>&amp;Copy Chart</source>
        <translation>&amp;Kopírovat graf</translation>
    </message>
    <message>
        <source>Copied to the clipboard</source>
        <translation>Zkopírováno do schránky</translation>
    </message>
    <message>
        <source>&amp;Presentation</source>
        <translation>&amp;Prezentace</translation>
    </message>
    <message>
        <source>Full screen with the charts alone, for a projector (F11; Esc leaves)</source>
        <translation>Celá obrazovka jen s grafy, pro projektor (F11; Esc ji opustí)</translation>
    </message>
    <message>
        <source>Show the &amp;Editor</source>
        <translation>Zobrazit &amp;editor</translation>
    </message>
    <message>
        <source>Export &amp;Flight Data…</source>
        <translation>Exportovat &amp;data letu…</translation>
    </message>
    <message>
        <source>Every sampled curve of the flight in one table, a row per sample (CSV or JSON)</source>
        <translation>Všechny vzorkované křivky letu v jedné tabulce, řádek na každý vzorek (CSV nebo JSON)</translation>
    </message>
    <message>
        <source>CSV for a spreadsheet, numbers as this language writes them (*.csv)</source>
        <translation>CSV pro tabulkový procesor, čísla v zápisu tohoto jazyka (*.csv)</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;CSV data for scripts (*.csv)</source>
        <translation>Obrázek PNG (*.png);;Kresba SVG (*.svg);;Data CSV pro skripty (*.csv)</translation>
    </message>
    <message>
        <source>Export Flight Data</source>
        <translation>Exportovat data letu</translation>
    </message>
    <message>
        <source>CSV data for scripts (*.csv);;JSON data (*.json)</source>
        <translation>Data CSV pro skripty (*.csv);;Data JSON (*.json)</translation>
    </message>
    <message>
        <source>; escapes the Earth</source>
        <translation>; uniká ze Země</translation>
    </message>
    <message>
        <source>; reaches orbit: perigee %1 km, apogee of the orbit %2 km</source>
        <translation>; dosáhne oběžné dráhy: perigeum %1 km, apogeum dráhy %2 km</translation>
    </message>
    <message>
        <source>; does not reach orbit: its orbit runs into the Earth (%1 m/s in space, %2 of the circular velocity)</source>
        <translation>; nedosáhne oběžné dráhy: jeho dráha protíná Zemi (%1 m/s v prostoru, %2 kruhové rychlosti)</translation>
    </message>
    <message>
        <source>; does not reach orbit: its perigee, %1 km, is below %2 km</source>
        <translation>; nedosáhne oběžné dráhy: jeho perigeum, %1 km, je pod %2 km</translation>
    </message>
    <message>
        <source>&amp;Pin Run</source>
        <translation>&amp;Připnout běh</translation>
    </message>
    <message>
        <source>Keeps the current solution as a reference run that every chart draws beside the scenario (%1)</source>
        <translation>Ponechá aktuální řešení jako srovnávací běh, který každý graf vykreslí vedle scénáře (%1)</translation>
    </message>
    <message>
        <source>Tool Bar</source>
        <translation>Panel nástrojů</translation>
    </message>
    <message>
        <source>Compare</source>
        <comment>tab</comment>
        <translation>Srovnání</translation>
    </message>
    <message>
        <source>Pinned as “%1”: the charts draw it dashed beside the scenario; the Compare tab lists it</source>
        <translation>Připnuto jako „%1“: grafy ho kreslí čárkovaně vedle scénáře; karta Srovnání ho uvádí</translation>
    </message>
    <message>
        <source>&amp;Export Comparison…</source>
        <translation>&amp;Exportovat porovnání…</translation>
    </message>
    <message>
        <source>&amp;Copy Comparison</source>
        <translation>&amp;Kopírovat porovnání</translation>
    </message>
    <message>
        <source>The pinned runs and the current scenario side by side, and sweeps of a number</source>
        <translation>Připnuté běhy a aktuální scénář vedle sebe a studie jednoho čísla</translation>
    </message>
    <message>
        <source>Pinned runs</source>
        <comment>tab</comment>
        <translation>Připnuté běhy</translation>
    </message>
    <message>
        <source>Sweep</source>
        <comment>tab</comment>
        <translation>Parametrická studie</translation>
    </message>
    <message>
        <source>One number of the scenario varied over a range: the results against it, and every variant on the charts</source>
        <translation>Jedno číslo scénáře měněné v rozsahu: výsledky v závislosti na něm a každá varianta v grafech</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Zpět</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Znovu</translation>
    </message>
    <message>
        <source>Fields that are not numbers</source>
        <translation>Pole, která nejsou čísla</translation>
    </message>
    <message>
        <source>The file would keep the last number of these fields, not what they show:</source>
        <translation>Soubor by u těchto polí uložil jejich poslední číslo, ne to, co ukazují:</translation>
    </message>
    <message>
        <source>Save Anyway</source>
        <translation>Přesto uložit</translation>
    </message>
</context>
<context>
    <name>ascent::ui::MassBudgetChart</name>
    <message>
        <source>%1: %2 kg</source>
        <translation>%1: %2 kg</translation>
    </message>
    <message>
        <source>Mass budget of the sub-rockets: m_0i = m_Ei + m_Pi + m_PLi (4.73, 4.88)</source>
        <translation>Hmotnostní struktura subraket: m_0i = m_Ei + m_Pi + m_PLi (4.73, 4.88)</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — neaktuální: vstup obsahuje chybu</translation>
    </message>
    <message>
        <source>empty mass m_E</source>
        <translation>prázdná hmotnost m_E</translation>
    </message>
    <message>
        <source>propellant m_P</source>
        <translation>pohonné látky m_P</translation>
    </message>
    <message>
        <source>payload m_PL (all above the stage)</source>
        <translation>užitečné zatížení m_PL (vše nad stupněm)</translation>
    </message>
    <message>
        <source>mass [kg]</source>
        <translation>hmotnost [kg]</translation>
    </message>
    <message>
        <source>sub-rocket</source>
        <translation>subraketa</translation>
    </message>
    <message>
        <source>stage %1</source>
        <translation>%1. stupeň</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>stupeň</translation>
    </message>
</context>
<context>
    <name>ascent::ui::OrbitChart</name>
    <message>
        <source>h = %1 km</source>
        <translation>h = %1 km</translation>
    </message>
    <message>
        <source>burnout: h = %1 km, v = %2 m/s</source>
        <translation>dohoření: h = %1 km, v = %2 m/s</translation>
    </message>
    <message>
        <source>perigee: h = %1 km</source>
        <translation>perigeum: h = %1 km</translation>
    </message>
    <message>
        <source>apogee: h = %1 km</source>
        <translation>apogeum: h = %1 km</translation>
    </message>
    <message>
        <source>curve</source>
        <translation>křivka</translation>
    </message>
    <message>
        <source>Orbit of the burnout state</source>
        <translation>Oběžná dráha stavu při dohoření</translation>
    </message>
    <message>
        <source>Orbit: %1</source>
        <translation>Oběžná dráha: %1</translation>
    </message>
    <message>
        <source>Orbit: it needs inverse-square gravity, g = g_0 (R / r)²</source>
        <translation>Oběžná dráha: potřebuje gravitaci úměrnou 1/r², g = g_0 (R / r)²</translation>
    </message>
    <message>
        <source>Orbit: the flight ends before its final burnout</source>
        <translation>Oběžná dráha: let skončí před posledním dohořením</translation>
    </message>
    <message>
        <source>Orbit of the burnout state, to scale: reached, %1 × %2 km, period %3 min</source>
        <translation>Oběžná dráha stavu při dohoření, v měřítku: dosažena, %1 × %2 km, oběžná doba %3 min</translation>
    </message>
    <message>
        <source>Orbit of the burnout state, to scale: it escapes from the Earth</source>
        <translation>Oběžná dráha stavu při dohoření, v měřítku: raketa unikne ze Země</translation>
    </message>
    <message>
        <source>Orbit of the burnout state, to scale: not reached, the perigee is below %1 km</source>
        <translation>Oběžná dráha stavu při dohoření, v měřítku: nedosažena, perigeum je pod %1 km</translation>
    </message>
    <message>
        <source>x [km], from the Earth&apos;s centre</source>
        <translation>x [km] od středu Země</translation>
    </message>
    <message>
        <source>y [km], up through the pad</source>
        <translation>y [km] vzhůru přes rampu</translation>
    </message>
    <message>
        <source>Earth&apos;s surface, R = %1 km</source>
        <translation>povrch Země, R = %1 km</translation>
    </message>
    <message>
        <source>edge of space, h = 100 km</source>
        <translation>hranice vesmíru, h = 100 km</translation>
    </message>
    <message>
        <source>flight, relative to the ground</source>
        <translation>let vůči zemi</translation>
    </message>
    <message>
        <source>orbit of the burnout state (inertial)</source>
        <translation>oběžná dráha stavu při dohoření (inerciální)</translation>
    </message>
    <message>
        <source>burnout</source>
        <translation>dohoření</translation>
    </message>
    <message>
        <source>perigee</source>
        <translation>perigeum</translation>
    </message>
    <message>
        <source>apogee</source>
        <translation>apogeum</translation>
    </message>
</context>
<context>
    <name>ascent::ui::PayloadRatioFamilyDialog</name>
    <message>
        <source>Curves of Fig. 4-11</source>
        <translation>Křivky obr. 4-11</translation>
    </message>
    <message>
        <source>Structural ratios ε of the curves</source>
        <translation>Konstrukční poměry ε křivek</translation>
    </message>
    <message>
        <source>Structural ratio ε = m_E / (m_E + m_P) (4.82) of each curve, separated by semicolons or spaces; each strictly between 0 and 1</source>
        <translation>Konstrukční poměr ε = m_E / (m_E + m_P) (4.82) každé křivky, oddělené středníky nebo mezerami; každý ostře mezi 0 a 1</translation>
    </message>
    <message>
        <source>Largest payload ratio λ shown</source>
        <translation>Největší zobrazený poměr užitečného zatížení λ</translation>
    </message>
    <message>
        <source>Payload ratio λ = m_PL / (m_E + m_P) (4.78) at the right end of the axis</source>
        <translation>Poměr užitečného zatížení λ = m_PL / (m_E + m_P) (4.78) na pravém konci osy</translation>
    </message>
    <message>
        <source>Structural ratios &amp;ε:</source>
        <translation>Konstrukční poměry &amp;ε:</translation>
    </message>
    <message>
        <source>Largest payload ratio &amp;λ:</source>
        <translation>Největší poměr užitečného zatížení &amp;λ:</translation>
    </message>
    <message>
        <source>ε: &apos;%1&apos; is not a number strictly between 0 and 1</source>
        <translation>ε: &apos;%1&apos; není číslo ostře mezi 0 a 1</translation>
    </message>
    <message>
        <source>ε: give at least one structural ratio</source>
        <translation>ε: zadejte alespoň jeden konstrukční poměr</translation>
    </message>
    <message>
        <source>ε: at most 12 curves</source>
        <translation>ε: nejvýše 12 křivek</translation>
    </message>
    <message>
        <source>λ: must be a number from 0.01 to 100</source>
        <translation>λ: musí být číslo od 0,01 do 100</translation>
    </message>
</context>
<context>
    <name>ascent::ui::PayloadRatioMapChart</name>
    <message>
        <source>ε = %1 (stage %2)</source>
        <translation>ε = %1 (%2. stupeň)</translation>
    </message>
    <message>
        <source>stage %1: </source>
        <translation>%1. stupeň: </translation>
    </message>
    <message>
        <source>Ideal velocity per specific impulse V_f / I_sp = ln((1 + λ) / (ε + λ)), (4.87)</source>
        <translation>Finální rychlost na jednotku specifického impulsu V_f / I_sp = ln((1 + λ) / (ε + λ)), (4.87)</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — neaktuální: vstup obsahuje chybu</translation>
    </message>
    <message>
        <source>payload ratio λ = m_PL / (m_E + m_P) [1]</source>
        <translation>dopravní číslo λ = m_PL / (m_E + m_P) [1]</translation>
    </message>
    <message>
        <source>V_f / I_sp [1]</source>
        <translation>V_f / I_sp [1]</translation>
    </message>
    <message>
        <source>ε = %1</source>
        <translation>ε = %1</translation>
    </message>
    <message>
        <source>design point</source>
        <translation>návrhový bod</translation>
    </message>
    <message>
        <source>Fig. 4-11 of the book</source>
        <translation>obr. 4-11 učebnice</translation>
    </message>
    <message>
        <source>%1λ = %2, ε = %3, ΔV = %4 m/s</source>
        <translation>%1λ = %2, ε = %3, ΔV = %4 m/s</translation>
    </message>
    <message>
        <source>the book&apos;s point, λ = %1, ε = %2: ΔV = %3 m/s at I_sp = %4 m/s</source>
        <translation>bod z učebnice, λ = %1, ε = %2: ΔV = %3 m/s při I_sp = %4 m/s</translation>
    </message>
    <message>
        <source>one stage of the same masses: λ = %1, ΔV = %2 m/s</source>
        <translation>jeden stupeň týchž hmotností: λ = %1, ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>one stage of the same masses</source>
        <translation>jeden stupeň týchž hmotností</translation>
    </message>
</context>
<context>
    <name>ascent::ui::ScenarioDocument</name>
    <message>
        <source>The scenario has no file yet; choose one with Save As.</source>
        <translation>Scénář zatím nemá soubor; zvolte jej příkazem Uložit jako.</translation>
    </message>
    <message>
        <source>Run %1</source>
        <translation>Běh %1</translation>
    </message>
    <message>
        <source>Only a solved scenario can be pinned: the input has an error.</source>
        <translation>Připnout lze jen vyřešený scénář: vstup obsahuje chybu.</translation>
    </message>
    <message>
        <source>At most %1 runs can be pinned; remove one first.</source>
        <translation>Připnout lze nejvýše %1 běhů; nejprve nějaký odstraňte.</translation>
    </message>
    <message>
        <source>Make %1 the scenario</source>
        <translation>Nastavit %1 jako scénář</translation>
    </message>
</context>
<context>
    <name>ascent::ui::ScenarioEditor</name>
    <message>
        <source>Edit title</source>
        <translation>Upravit název</translation>
    </message>
    <message>
        <source>optional</source>
        <translation>nepovinné</translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation>Upravit hodnotu: %1</translation>
    </message>
    <message>
        <source>payload ratio λ</source>
        <translation>dopravní číslo λ</translation>
    </message>
    <message>
        <source>Change how stage %1&apos;s mass is given</source>
        <translation>Změnit zadání hmotnosti %1. stupně</translation>
    </message>
    <message>
        <source>Change how stage %1&apos;s propulsion is given</source>
        <translation>Změnit zadání pohonu %1. stupně</translation>
    </message>
    <message>
        <source>Change gravity model</source>
        <translation>Změnit model gravitace</translation>
    </message>
    <message>
        <source>Dimensionless mode</source>
        <translation>Bezrozměrový režim</translation>
    </message>
    <message>
        <source>Add stage</source>
        <translation>Přidat stupeň</translation>
    </message>
    <message>
        <source>Remove stage %1</source>
        <translation>Odebrat %1. stupeň</translation>
    </message>
    <message>
        <source>Move stage %1 down the stack</source>
        <translation>Posunout %1. stupeň níž</translation>
    </message>
    <message>
        <source>Move stage %1 up the stack</source>
        <translation>Posunout %1. stupeň výš</translation>
    </message>
    <message>
        <source>The input has errors: these numbers belong to the last valid input.</source>
        <translation>Vstup obsahuje chyby: tyto hodnoty patří k poslednímu platnému vstupu.</translation>
    </message>
    <message>
        <source>The input has errors: nothing to show yet.</source>
        <translation>Vstup obsahuje chyby: zatím není co zobrazit.</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Raketa</translation>
    </message>
    <message>
        <source>Stage %1</source>
        <translation>%1. stupeň</translation>
    </message>
    <message>
        <source>Messages about the input</source>
        <translation>Zprávy o vstupu</translation>
    </message>
    <message>
        <source>I_sp (m/s)</source>
        <translation>I_sp (m/s)</translation>
    </message>
    <message>
        <source>I_sp (s)</source>
        <translation>I_sp (s)</translation>
    </message>
    <message>
        <source>F (N)</source>
        <translation>F (N)</translation>
    </message>
    <message>
        <source>ṁ_P (kg/s)</source>
        <translation>ṁ_P (kg/s)</translation>
    </message>
    <message>
        <source>&amp;Title</source>
        <translation>Náz&amp;ev</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Název</translation>
    </message>
    <message>
        <source>Title of the scenario, shown in reports</source>
        <translation>Název scénáře, uvádí se v protokolech</translation>
    </message>
    <message>
        <source>&amp;Payload mass m_PL (kg)</source>
        <translation>&amp;Užitečné zatížení m_PL (kg)</translation>
    </message>
    <message>
        <source>Payload mass m_PL in kilograms</source>
        <translation>Užitečné zatížení m_PL v kilogramech</translation>
    </message>
    <message>
        <source>Payload mass m_PL in kg: what the last stage carries, (4.73)</source>
        <translation>Užitečné zatížení m_PL v kg: to, co nese poslední stupeň, (4.73)</translation>
    </message>
    <message>
        <source>&amp;Launch mass m_0 (kg)</source>
        <translation>Vzletová &amp;hmotnost m_0 (kg)</translation>
    </message>
    <message>
        <source>&amp;Gravity</source>
        <translation>&amp;Gravitace</translation>
    </message>
    <message>
        <source>Gravity model</source>
        <translation>Model gravitace</translation>
    </message>
    <message>
        <source>Gravity model: none (ideal velocity only, as in Example 4.3), constant g = g_0 (the book&apos;s vertical ascent, 4.96), or inverse square g = g_0 (r_z / (r_z + h))²</source>
        <translation>Model gravitace: žádná (jen ideální charakteristická rychlost, jako v příkladu 4.3), konstantní g = g_0 (vertikální vzlet podle učebnice, 4.96), nebo úměrná 1/r²: g = g_0 (r_z / (r_z + h))²</translation>
    </message>
    <message>
        <source>none</source>
        <translation>žádná</translation>
    </message>
    <message>
        <source>constant g_0</source>
        <translation>konstantní g_0</translation>
    </message>
    <message>
        <source>inverse square</source>
        <translation>úměrná 1/r²</translation>
    </message>
    <message>
        <source>Standard gravity g_0 in metres per second squared</source>
        <translation>Tíhové zrychlení g_0 v metrech za sekundu na druhou</translation>
    </message>
    <message>
        <source>Standard gravity g_0 in m/s², 9.80665 m/s² at sea level, (4.96)</source>
        <translation>Tíhové zrychlení g_0 v m/s², na hladině moře 9.80665 m/s², (4.96)</translation>
    </message>
    <message>
        <source>Earth &amp;radius r_z (m)</source>
        <translation>&amp;Poloměr Země r_z (m)</translation>
    </message>
    <message>
        <source>Earth radius r_z in metres</source>
        <translation>Poloměr Země r_z v metrech</translation>
    </message>
    <message>
        <source>&amp;Dimensionless: λ, ε and I_sp only (Fig. 4-11)</source>
        <translation>&amp;Bezrozměrově: jen λ, ε a I_sp (obr. 4-11)</translation>
    </message>
    <message>
        <source>One stage given by its payload ratio λ, structural ratio ε and specific impulse I_sp, as in Fig. 4-11: V_f = I_sp ln((1 + λ) / (ε + λ)), (4.87)</source>
        <translation>Jeden stupeň zadaný dopravním číslem λ, konstrukčním číslem ε a specifickým impulsem I_sp jako na obr. 4-11: V_f = I_sp ln((1 + λ) / (ε + λ)), (4.87)</translation>
    </message>
    <message>
        <source>Dimensionless rocket</source>
        <translation>Bezrozměrová raketa</translation>
    </message>
    <message>
        <source>Payload ratio &amp;λ</source>
        <translation>Dopravní číslo &amp;λ</translation>
    </message>
    <message>
        <source>Payload ratio λ</source>
        <translation>Dopravní číslo λ</translation>
    </message>
    <message>
        <source>Payload ratio λ = m_PL / (m_E + m_P), (4.78)</source>
        <translation>Dopravní číslo λ = m_PL / (m_E + m_P), (4.78)</translation>
    </message>
    <message>
        <source>Structural ratio &amp;ε</source>
        <translation>Konstrukční číslo &amp;ε</translation>
    </message>
    <message>
        <source>Structural ratio ε</source>
        <translation>Konstrukční číslo ε</translation>
    </message>
    <message>
        <source>Specific impulse &amp;I_sp (m/s)</source>
        <translation>Specifický impuls &amp;I_sp (m/s)</translation>
    </message>
    <message>
        <source>Specific impulse I_sp in metres per second</source>
        <translation>Specifický impuls I_sp v metrech za sekundu</translation>
    </message>
    <message>
        <source>Stages, from the first (lowest) up</source>
        <translation>Stupně od prvního (nejnižšího) nahoru</translation>
    </message>
    <message>
        <source>Mass given as</source>
        <translation>Zadání hmotnosti</translation>
    </message>
    <message>
        <source>m_E or m_i (kg)</source>
        <translation>m_E nebo m_i (kg)</translation>
    </message>
    <message>
        <source>m_P (kg) or ε</source>
        <translation>m_P (kg) nebo ε</translation>
    </message>
    <message>
        <source>Propulsion</source>
        <translation>Pohon</translation>
    </message>
    <message>
        <source>I_sp or F</source>
        <translation>I_sp nebo F</translation>
    </message>
    <message>
        <source>Stages</source>
        <translation>Stupně</translation>
    </message>
    <message>
        <source>Stage %1: how the mass is given</source>
        <translation>%1. stupeň: zadání hmotnosti</translation>
    </message>
    <message>
        <source>How the stage&apos;s mass is given: empty and propellant mass (m_E, m_P), stage mass and structural ratio (m_i, ε = m_E / m_i, 4.82), or stage mass and propellant mass</source>
        <translation>Jak je zadána hmotnost stupně: prázdnou hmotností a hmotností pohonných látek (m_E, m_P), hmotností stupně a konstrukčním číslem (m_i, ε = m_E / m_i, 4.82), nebo hmotností stupně a hmotností pohonných látek</translation>
    </message>
    <message>
        <source>Stage %1: how the propulsion is given</source>
        <translation>%1. stupeň: zadání pohonu</translation>
    </message>
    <message>
        <source>&amp;Add stage</source>
        <translation>Přid&amp;at stupeň</translation>
    </message>
    <message>
        <source>Adds a stage on top, a copy of the highest one</source>
        <translation>Přidá navrch nový stupeň jako kopii nejvyššího</translation>
    </message>
    <message>
        <source>Re&amp;move stage</source>
        <translation>O&amp;debrat stupeň</translation>
    </message>
    <message>
        <source>Remove stage</source>
        <translation>Odebrat stupeň</translation>
    </message>
    <message>
        <source>Removes the selected stage (the highest where none is selected)</source>
        <translation>Odebere vybraný stupeň (není-li žádný vybrán, pak nejvyšší)</translation>
    </message>
    <message>
        <source>Move stage down the stack</source>
        <translation>Posunout stupeň níž</translation>
    </message>
    <message>
        <source>Move stage up the stack</source>
        <translation>Posunout stupeň výš</translation>
    </message>
    <message>
        <source>Derived from the input</source>
        <translation>Odvozeno ze vstupu</translation>
    </message>
    <message>
        <source>Numbers derived from the input</source>
        <translation>Hodnoty odvozené ze vstupu</translation>
    </message>
    <message>
        <source>Computed by the model from the input; read-only</source>
        <translation>Vypočteno modelem ze vstupu; jen pro čtení</translation>
    </message>
    <message>
        <source>launch mass m_0 (kg), (4.73)</source>
        <translation>vzletová hmotnost m_0 (kg), (4.73)</translation>
    </message>
    <message>
        <source>burnout mass m_f (kg)</source>
        <translation>finální hmotnost m_f (kg)</translation>
    </message>
    <message>
        <source>payload m_PL (kg), (4.88)</source>
        <translation>užitečné zatížení m_PL (kg), (4.88)</translation>
    </message>
    <message>
        <source>mass ratio μ = m_0 / m_f, (4.76)</source>
        <translation>hmotnostní číslo μ = m_0 / m_f, (4.76)</translation>
    </message>
    <message>
        <source>payload ratio λ, (4.78)</source>
        <translation>dopravní číslo λ, (4.78)</translation>
    </message>
    <message>
        <source>structural ratio ε, (4.82)</source>
        <translation>konstrukční číslo ε, (4.82)</translation>
    </message>
    <message>
        <source>specific impulse I_sp (m/s)</source>
        <translation>specifický impuls I_sp (m/s)</translation>
    </message>
    <message>
        <source>specific impulse I_sp (s)</source>
        <translation>specifický impuls I_sp (s)</translation>
    </message>
    <message>
        <source>thrust F (N), (4.65)</source>
        <translation>tah F (N), (4.65)</translation>
    </message>
    <message>
        <source>burn time t_f (s), (4.99)</source>
        <translation>doba hoření t_f (s), (4.99)</translation>
    </message>
    <message>
        <source>thrust-to-weight F / (m_0 g_0)</source>
        <translation>poměr tahu a tíhy F / (m_0 g_0)</translation>
    </message>
    <message>
        <source>ideal velocity ΔV (m/s), (4.8, 4.13)</source>
        <translation>ideální rychlost ΔV (m/s), (4.8, 4.13)</translation>
    </message>
    <message>
        <source>burnout velocity V_f (m/s)</source>
        <translation>finální rychlost V_f (m/s)</translation>
    </message>
    <message>
        <source>burnout altitude h_f (m)</source>
        <translation>finální výška h_f (m)</translation>
    </message>
    <message>
        <source>apogee h_max (m), (4.110)</source>
        <translation>absolutní dostup h_max (m), (4.110)</translation>
    </message>
    <message>
        <source>time of apogee t_max (s)</source>
        <translation>čas dosažení dostupu t_max (s)</translation>
    </message>
    <message>
        <source>&amp;Standard gravity g_0 (m/s²)</source>
        <translation>&amp;Tíhové zrychlení g_0 (m/s²)</translation>
    </message>
    <message>
        <source>dimensionless empty mass m_E / m_0, (4.75)</source>
        <translation>podíl prázdné hmotnosti m_E / m_0, (4.75)</translation>
    </message>
    <message>
        <source>dimensionless propellant mass m_P / m_0</source>
        <translation>podíl pohonných látek m_P / m_0</translation>
    </message>
    <message>
        <source>dimensionless payload m_PL / m_0</source>
        <translation>podíl užitečného zatížení m_PL / m_0</translation>
    </message>
    <message>
        <source>existence check: their sum is 1, (4.74)</source>
        <translation>rovnice existence: součet je 1, (4.74)</translation>
    </message>
    <message numerus="yes">
        <source>table (%n row(s))</source>
        <translation>
            <numerusform>tabulka (%n řádek)</numerusform>
            <numerusform>tabulka (%n řádky)</numerusform>
            <numerusform>tabulka (%n řádků)</numerusform>
        </translation>
    </message>
    <message>
        <source>This stage&apos;s C_D is a table over the Mach number from the scenario file; it is kept as it is and edited in the file.</source>
        <translation>Součinitel C_D tohoto stupně je tabulka v závislosti na Machově čísle ze souboru scénáře; zůstává beze změny a upravuje se v souboru.</translation>
    </message>
    <message>
        <source>Change atmosphere model</source>
        <translation>Změnit model atmosféry</translation>
    </message>
    <message>
        <source>Switch the gravity turn on</source>
        <translation>Zapnout gravitační obrat</translation>
    </message>
    <message>
        <source>Switch the gravity turn off</source>
        <translation>Vypnout gravitační obrat</translation>
    </message>
    <message>
        <source>Air, drag and gravity turn (numerical flight)</source>
        <translation>Atmosféra, odpor a gravitační obrat (numerický výpočet letu)</translation>
    </message>
    <message>
        <source>A&amp;tmosphere</source>
        <translation>A&amp;tmosféra</translation>
    </message>
    <message>
        <source>Atmosphere model</source>
        <translation>Model atmosféry</translation>
    </message>
    <message>
        <source>none (vacuum)</source>
        <translation>žádná (vakuum)</translation>
    </message>
    <message>
        <source>US Standard Atmosphere 1976</source>
        <translation>standardní atmosféra USA 1976</translation>
    </message>
    <message>
        <source>Without an atmosphere model the drag coefficients, reference areas and nozzle exit areas below have no effect.</source>
        <translation>Bez modelu atmosféry nemají součinitele odporu, vztažné plochy ani plochy ústí trysek níže žádný vliv.</translation>
    </message>
    <message>
        <source>Gravity &amp;turn (pitch-over)</source>
        <translation>Gravitační &amp;obrat (manévr náklonu)</translation>
    </message>
    <message>
        <source>Gravity turn</source>
        <translation>Gravitační obrat</translation>
    </message>
    <message>
        <source>Pitch-over time t (s)</source>
        <translation>Čas manévru náklonu t (s)</translation>
    </message>
    <message>
        <source>Pitch-over time t in seconds</source>
        <translation>Čas manévru náklonu t v sekundách</translation>
    </message>
    <message>
        <source>Pitch-over time t in s since lift-off: the flight is vertical until then</source>
        <translation>Čas manévru náklonu t v s od vzletu: do té doby je let vertikální</translation>
    </message>
    <message>
        <source>Flight-path angle γ after the pitch-over in degrees</source>
        <translation>Sklon dráhy letu γ po manévru náklonu ve stupních</translation>
    </message>
    <message>
        <source>Flight-path angle γ in degrees set at the pitch-over, above 0 and at most 90 (90: the flight stays vertical), (4.56)</source>
        <translation>Sklon dráhy letu γ ve stupních nastavený při manévru náklonu, větší než 0 a nejvýše 90 (90: let zůstane vertikální), (4.56)</translation>
    </message>
    <message>
        <source>Angle γ after the pitch-over (°)</source>
        <translation>Sklon γ po manévru náklonu (°)</translation>
    </message>
    <message>
        <source>Gravity turn: vertical until the pitch-over time, then the flight-path angle γ is set and follows (4.56), with the thrust along the body at the angle of attack α to the velocity (α_F = α). Off: a vertical flight.</source>
        <translation>Gravitační obrat: do času manévru náklonu vertikální let, pak se nastaví sklon dráhy letu γ a dále se řídí rovnicí (4.56), s tahem v ose tělesa pod úhlem náběhu α k rychlosti (α_F = α). Vypnuto: vertikální let.</translation>
    </message>
    <message>
        <source>Angle of attack α after the pitch-over in degrees, optional</source>
        <translation>Úhel náběhu α po manévru náklonu ve stupních, nepovinný</translation>
    </message>
    <message>
        <source>Angle of attack α in degrees, from −90 to 90, held from the pitch-over on between the body axis (and the thrust, α_F = α) and the velocity: F cos α in (4.55), F sin α and the lift L in (4.56), F (1 − cos α) lost to steering. Empty or 0: the thrust along the velocity.</source>
        <translation>Úhel náběhu α ve stupních, od −90 do 90, držený od manévru náklonu mezi podélnou osou tělesa (a tahem, α_F = α) a rychlostí: F cos α v (4.55), F sin α a vztlak L v (4.56), F (1 − cos α) jsou ztráty řízením. Prázdné pole nebo 0: tah ve směru rychlosti.</translation>
    </message>
    <message>
        <source>0</source>
        <translation>0</translation>
    </message>
    <message>
        <source>Lift of each stage: the analytic polar (4.35–4.39), the lift-curve slope and the hypersonic forms (4.45, 4.46); they act with the atmosphere and an angle of attack:</source>
        <translation>Vztlak každého stupně: analytická polára (4.35–4.39), sklon vztlakové čáry a hypersonické vztahy (4.45, 4.46); působí s modelem atmosféry a nenulovým úhlem náběhu:</translation>
    </message>
    <message>
        <source>Lift of the stages</source>
        <translation>Vztlak stupňů</translation>
    </message>
    <message>
        <source>m_E, m_P</source>
        <translation>m_E, m_P</translation>
    </message>
    <message>
        <source>m_i, ε</source>
        <translation>m_i, ε</translation>
    </message>
    <message>
        <source>m_i, m_P</source>
        <translation>m_i, m_P</translation>
    </message>
    <message>
        <source>Angle of attack α (°)</source>
        <translation>Úhel náběhu α (°)</translation>
    </message>
    <message>
        <source>apogee h_max (m), numerical flight (4.55, 4.56)</source>
        <translation>absolutní dostup h_max (m), numerický let (4.55, 4.56)</translation>
    </message>
    <message>
        <source>Leave dimensionless mode</source>
        <translation>Opustit bezrozměrový režim</translation>
    </message>
    <message>
        <source>Launch mass m_0 = m_E + m_P + m_PL in kg, (4.73). It defines the stage here: a single stage given by its structural ratio ε.</source>
        <translation>Vzletová hmotnost m_0 = m_E + m_P + m_PL v kg, (4.73). Zde určuje stupeň: jediný stupeň zadaný konstrukčním číslem ε.</translation>
    </message>
    <message>
        <source>Launch mass m_0 = m_PL + Σ m_i in kg, (4.74), from the stages and the payload. It can be typed only for a single stage given by its structural ratio ε; change the masses of the stages instead.</source>
        <translation>Vzletová hmotnost m_0 = m_PL + Σ m_i v kg, (4.74), ze stupňů a užitečného zatížení. Zadat ji lze jen pro jediný stupeň zadaný konstrukčním číslem ε; změňte místo toho hmotnosti stupňů.</translation>
    </message>
    <message>
        <source>Launch mass m_0 in kilograms</source>
        <translation>Vzletová hmotnost m_0 v kilogramech</translation>
    </message>
    <message>
        <source>Moves the selected stage one place lower, one row up in the table: it fires one stage earlier</source>
        <translation>Posune vybraný stupeň o jedno místo níž, o řádek nahoru v tabulce: zapálí se o jeden stupeň dříve</translation>
    </message>
    <message>
        <source>Moves the selected stage one place higher, one row down in the table: it fires one stage later</source>
        <translation>Posune vybraný stupeň o jedno místo výš, o řádek dolů v tabulce: zapálí se o jeden stupeň později</translation>
    </message>
    <message>
        <source>Move do&amp;wn the stack</source>
        <translation>P&amp;osunout níž</translation>
    </message>
    <message>
        <source>Move &amp;up the stack</source>
        <translation>Posunout &amp;výš</translation>
    </message>
    <message>
        <source>Atmosphere model: none (vacuum, as the closed forms assume) or the US Standard Atmosphere 1976 up to 1000 km, whose density, pressure and speed of sound give the drag (4.28), the altitude thrust (4.23) and the Mach number (4.30)</source>
        <translation>Model atmosféry: žádný (vakuum, jak předpokládá analytické řešení) nebo standardní atmosféra USA 1976 do 1000 km, jejíž hustota, tlak a rychlost zvuku určují odpor (4.28), výškový tah (4.23) a Machovo číslo (4.30)</translation>
    </message>
    <message>
        <source>Fly over a round Earth</source>
        <translation>Let nad kulatou Zemí</translation>
    </message>
    <message>
        <source>Fly over a flat Earth</source>
        <translation>Let nad plochou Zemí</translation>
    </message>
    <message>
        <source>Earth radius r_z in m, used by inverse-square gravity and the round Earth, (4.57)</source>
        <translation>Poloměr Země r_z v m pro gravitaci úměrné 1/r² a pro kulatou Zemi, (4.57)</translation>
    </message>
    <message>
        <source>Round &amp;Earth: curvature in (4.56)</source>
        <translation>&amp;Kulatá Země: zakřivení v (4.56)</translation>
    </message>
    <message>
        <source>Round Earth</source>
        <translation>Kulatá Země</translation>
    </message>
    <message>
        <source>Keeps the term V² cos γ / (r_z + h) in (4.56) and measures the downrange along the ground, so that a fast flight curves round the Earth; on by default with inverse-square gravity. It changes only a flight that is not vertical.</source>
        <translation>Ponechá člen V² cos γ / (r_z + h) v (4.56) a měří dolet podél povrchu, takže rychlý let se stáčí kolem Země; ve výchozím stavu zapnuto s gravitací klesající se čtvercem vzdálenosti. Mění jen let, který není svislý.</translation>
    </message>
    <message>
        <source>Launch site&apos;s &amp;latitude φ (°)</source>
        <translation>Zeměpisná šíř&amp;ka místa startu φ (°)</translation>
    </message>
    <message>
        <source>Latitude of the launch site in degrees</source>
        <translation>Zeměpisná šířka místa startu ve stupních</translation>
    </message>
    <message>
        <source>Latitude φ of the launch site in degrees, from −90 to 90 (empty: the equator). The Earth&apos;s rotation adds ω_E (r_z + h) cos φ eastward to the velocity of the orbit at burnout; with inverse-square gravity.</source>
        <translation>Zeměpisná šířka φ místa startu ve stupních, od −90 do 90 (prázdné: rovník). Rotace Země přidá k rychlosti dráhy po dohoření ω_E (r_z + h) cos φ směrem na východ; s gravitací klesající se čtvercem vzdálenosti.</translation>
    </message>
    <message>
        <source>Launch a&amp;zimuth A (°)</source>
        <translation>A&amp;zimut startu A (°)</translation>
    </message>
    <message>
        <source>Launch azimuth in degrees from north</source>
        <translation>Azimut startu ve stupních od severu</translation>
    </message>
    <message>
        <source>Azimuth A of the flight in degrees from north, clockwise, from 0 to 360 (empty: 90, due east): how much of the Earth&apos;s rotation lies in the flight&apos;s plane (sin A) and across it (cos A).</source>
        <translation>Azimut A letu ve stupních od severu po směru hodinových ručiček, od 0 do 360 (prázdné: 90, přímo na východ): jak velká část rotace Země leží v rovině letu (sin A) a napříč ní (cos A).</translation>
    </message>
    <message>
        <source>How the stage&apos;s propulsion is given: specific impulse I_sp in m/s (= W_ef, 4.66), in seconds (I_sp / g_0), or thrust F, which needs the mass flow (I_sp = F / ṁ_P, 4.65). With a nozzle exit area these are the sea-level figures; the “vac” ones are the vacuum figures, F = F_vac − p_a S_e. A switch between the two keeps the engine: F_vac = F_0 + p_0 S_e.</source>
        <translation>Jak je zadán pohon stupně: měrný impulz I_sp v m/s (= W_ef, 4.66), v sekundách (I_sp / g_0), nebo tah F, který potřebuje hmotnostní průtok (I_sp = F / ṁ_P, 4.65). S výstupní plochou trysky jsou to hodnoty na hladině moře; hodnoty „vac“ jsou hodnoty ve vakuu, F = F_vac − p_a S_e. Přepnutí mezi nimi zachová motor: F_vac = F_0 + p_0 S_e.</translation>
    </message>
    <message>
        <source>I_sp,vac (m/s)</source>
        <translation>I_sp,vac (m/s)</translation>
    </message>
    <message>
        <source>I_sp,vac (s)</source>
        <translation>I_sp,vac (s)</translation>
    </message>
    <message>
        <source>F_vac (N)</source>
        <translation>F_vac (N)</translation>
    </message>
    <message>
        <source>Duration of the pitch-over (s)</source>
        <translation>Doba manévru náklonu (s)</translation>
    </message>
    <message>
        <source>Duration of the pitch-over in seconds, optional</source>
        <translation>Doba manévru náklonu v sekundách, nepovinná</translation>
    </message>
    <message>
        <source>Duration of the pitch-over in s, optional: γ is steered from 90° to the angle above at a constant rate over this time, the thrust tilted by the angle of attack (4.56) needs, and F (1 − cos α) is lost to steering. Empty: γ is set at once.</source>
        <translation>Doba manévru náklonu v s, nepovinná: γ se řízeně mění z 90° na úhel výše stálou rychlostí po tuto dobu, tah je skloněn o úhel náběhu, který vyžaduje (4.56), a F (1 − cos α) je ztráta řízením. Prázdné: γ se nastaví okamžitě.</translation>
    </message>
    <message>
        <source>at once</source>
        <translation>okamžitě</translation>
    </message>
    <message>
        <source>Drag and nozzle of each stage, and its coast before ignition; the drag of the stack is that of its lowest stage:</source>
        <translation>Odpor a tryska každého stupně a jeho let setrvačností před zapálením; odpor sestavy je odpor jejího nejnižšího stupně:</translation>
    </message>
    <message>
        <source>Drag, nozzle and coast of the stages</source>
        <translation>Odpor, tryska a let setrvačností stupňů</translation>
    </message>
    <message>
        <source>empty + propellant</source>
        <translation>prázdná + pohonné látky</translation>
    </message>
    <message>
        <source>stage mass + ε</source>
        <translation>hmotnost stupně + ε</translation>
    </message>
    <message>
        <source>stage mass + propellant</source>
        <translation>hmotnost stupně + pohonné látky</translation>
    </message>
</context>
<context>
    <name>ascent::ui::SolutionChart</name>
    <message>
        <source>ε = %1, λ = %2: V_f / I_sp = %3</source>
        <translation>ε = %1, λ = %2: V_f / I_sp = %3</translation>
    </message>
    <message>
        <source>Velocity and altitude</source>
        <translation>Rychlost a výška</translation>
    </message>
    <message>
        <source>V_f / I_sp versus λ (Fig. 4-11)</source>
        <translation>V_f / I_sp v závislosti na λ (obr. 4-11)</translation>
    </message>
    <message>
        <source>Staging</source>
        <translation>Rozdělení na stupně</translation>
    </message>
    <message>
        <source>Mass budget</source>
        <translation>Hmotnostní struktura</translation>
    </message>
    <message>
        <source>t = %1 s, %2 %3</source>
        <translation>t = %1 s, %2 %3</translation>
    </message>
    <message>
        <source>no flight to integrate: every stage needs its propellant mass flow ṁ_P</source>
        <translation>není co integrovat: každý stupeň potřebuje spotřebu pohonných látek ṁ_P</translation>
    </message>
    <message>
        <source>the numerical flight was not computed</source>
        <translation>numerický výpočet letu nebyl proveden</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — neaktuální: vstup obsahuje chybu</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <source>Flight history</source>
        <translation>Průběh letu</translation>
    </message>
    <message>
        <source>q, M and γ</source>
        <translation>q, M a γ</translation>
    </message>
    <message>
        <source>Losses</source>
        <translation>Ztráty</translation>
    </message>
    <message>
        <source>Flow regime</source>
        <translation>Režim proudění</translation>
    </message>
    <message>
        <source>Aerodynamics</source>
        <translation>Aerodynamika</translation>
    </message>
    <message>
        <source>V(t), h(t)</source>
        <comment>tab</comment>
        <translation>V(t), h(t)</translation>
    </message>
    <message>
        <source>Fig. 4-11</source>
        <comment>tab</comment>
        <translation>Obr. 4-11</translation>
    </message>
    <message>
        <source>Staging</source>
        <comment>tab</comment>
        <translation>Stupně</translation>
    </message>
    <message>
        <source>Masses</source>
        <comment>tab</comment>
        <translation>Hmotnosti</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <comment>tab</comment>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <source>q, M, γ</source>
        <comment>tab</comment>
        <translation>q, M, γ</translation>
    </message>
    <message>
        <source>Losses</source>
        <comment>tab</comment>
        <translation>Ztráty</translation>
    </message>
    <message>
        <source>Flow</source>
        <comment>tab</comment>
        <translation>Proudění</translation>
    </message>
    <message>
        <source>Polar</source>
        <comment>tab</comment>
        <translation>Polára</translation>
    </message>
    <message>
        <source>m_2 = %1 kg: ΔV = %2 m/s</source>
        <translation>m_2 = %1 kg: ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>m_2 + … = %1 kg split optimally: ΔV = %2 m/s</source>
        <translation>m_2 + … = %1 kg optimálně rozděleno: ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>Orbit around the Earth</source>
        <translation>Oběžná dráha kolem Země</translation>
    </message>
    <message>
        <source>Orbit</source>
        <comment>tab</comment>
        <translation>Orbita</translation>
    </message>
    <message>
        <source>History</source>
        <comment>tab</comment>
        <translation>Průběh</translation>
    </message>
    <message>
        <source>Results against the swept value</source>
        <translation>Výsledky v závislosti na měněné hodnotě</translation>
    </message>
    <message>
        <source>Sweep</source>
        <comment>tab</comment>
        <translation>Studie</translation>
    </message>
    <message>
        <source>Variants of %1:</source>
        <translation>Varianty %1:</translation>
    </message>
</context>
<context>
    <name>ascent::ui::StagingChart</name>
    <message>
        <source>Ideal velocity versus the split between the stages (same m_0, ε and I_sp)</source>
        <translation>Ideální charakteristická rychlost v závislosti na rozdělení mezi stupně (stejné m_0, ε a I_sp)</translation>
    </message>
    <message>
        <source>Staging needs two or more stages</source>
        <translation>Rozdělení na stupně vyžaduje alespoň dva stupně</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — neaktuální: vstup obsahuje chybu</translation>
    </message>
    <message>
        <source>mass of the stages above the first [kg]</source>
        <translation>hmotnost stupňů nad prvním [kg]</translation>
    </message>
    <message>
        <source>mass of the second stage m_2 [kg]</source>
        <translation>hmotnost druhého stupně m_2 [kg]</translation>
    </message>
    <message>
        <source>one stage of the same masses</source>
        <translation>jeden stupeň týchž hmotností</translation>
    </message>
    <message>
        <source>given split</source>
        <translation>zadané rozdělení</translation>
    </message>
    <message>
        <source>optimal split</source>
        <translation>optimální rozdělení</translation>
    </message>
    <message>
        <source>given: m_2 + … = %1 kg, ΔV = %2 m/s</source>
        <translation>zadáno: m_2 + … = %1 kg, ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>given: m_2 = %1 kg, ΔV = %2 m/s</source>
        <translation>zadáno: m_2 = %1 kg, ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>optimum: m_2 + … = %1 kg, ΔV = %2 m/s</source>
        <translation>optimum: m_2 + … = %1 kg, ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>optimum: m_2 = %1 kg, ΔV = %2 m/s</source>
        <translation>optimum: m_2 = %1 kg, ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>one stage: ΔV = %1 m/s</source>
        <translation>jeden stupeň: ΔV = %1 m/s</translation>
    </message>
    <message>
        <source>ideal velocity ΔV (4.13) [m/s]</source>
        <translation>ideální charakteristická rychlost ΔV (4.13) [m/s]</translation>
    </message>
    <message>
        <source>ΔV, upper stages in the given proportions (4.13)</source>
        <translation>ΔV, horní stupně v zadaném poměru (4.13)</translation>
    </message>
    <message>
        <source>ΔV of the split (4.13)</source>
        <translation>ΔV daného rozdělení (4.13)</translation>
    </message>
    <message>
        <source>ΔV, upper stages split optimally</source>
        <translation>ΔV, horní stupně rozděleny optimálně</translation>
    </message>
</context>
<context>
    <name>ascent::ui::SweepChart</name>
    <message>
        <source>at %1: %2 m/s</source>
        <translation>při %1: %2 m/s</translation>
    </message>
    <message>
        <source>at %1: %2 km</source>
        <translation>při %1: %2 km</translation>
    </message>
    <message>
        <source>at %1 no solution: %2</source>
        <translation>při %1 bez řešení: %2</translation>
    </message>
    <message>
        <source>Results against the swept value</source>
        <translation>Výsledky v závislosti na měněné hodnotě</translation>
    </message>
    <message>
        <source>Results against %1, %2 variants</source>
        <translation>Výsledky v závislosti na: %1, %2 variant</translation>
    </message>
    <message>
        <source>swept value</source>
        <translation>měněná hodnota</translation>
    </message>
    <message>
        <source>value</source>
        <translation>hodnota</translation>
    </message>
    <message>
        <source>velocity [m/s]</source>
        <translation>rychlost [m/s]</translation>
    </message>
    <message>
        <source>altitude [km]</source>
        <translation>výška [km]</translation>
    </message>
    <message>
        <source>ideal velocity ΔV (4.13)</source>
        <translation>ideální rychlost ΔV (4.13)</translation>
    </message>
    <message>
        <source>burnout velocity V_f</source>
        <translation>rychlost na konci hoření V_f</translation>
    </message>
    <message>
        <source>gravity loss</source>
        <translation>gravitační ztráta</translation>
    </message>
    <message>
        <source>drag loss</source>
        <translation>ztráta odporem</translation>
    </message>
    <message>
        <source>burnout altitude h_f</source>
        <translation>výška na konci hoření h_f</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>vrchol dráhy h_max</translation>
    </message>
    <message>
        <source>no solution (the tooltip says why)</source>
        <translation>bez řešení (důvod v bublinové nápovědě)</translation>
    </message>
    <message>
        <source>the scenario&apos;s value</source>
        <translation>hodnota scénáře</translation>
    </message>
</context>
<context>
    <name>ascent::ui::SweepView</name>
    <message>
        <source>The scenario has no number to sweep.</source>
        <translation>Scénář nemá žádné číslo, které by šlo měnit.</translation>
    </message>
    <message>
        <source>“From” must be a number.</source>
        <translation>„Od“ musí být číslo.</translation>
    </message>
    <message>
        <source>“To” must be a number.</source>
        <translation>„Do“ musí být číslo.</translation>
    </message>
    <message>
        <source>“From” and “To” must differ.</source>
        <translation>„Od“ a „Do“ se musí lišit.</translation>
    </message>
    <message>
        <source>Every variant has a solution.</source>
        <translation>Každá varianta má řešení.</translation>
    </message>
    <message>
        <source>%1 of %2 variants have no solution, the first at %3: %4</source>
        <translation>%1 z %2 variant nemá řešení, první při %3: %4</translation>
    </message>
    <message>
        <source>&amp;Field:</source>
        <translation>V&amp;eličina:</translation>
    </message>
    <message>
        <source>F&amp;rom:</source>
        <translation>&amp;Od:</translation>
    </message>
    <message>
        <source>&amp;To:</source>
        <translation>&amp;Do:</translation>
    </message>
    <message>
        <source>&amp;Variants:</source>
        <translation>&amp;Variant:</translation>
    </message>
    <message>
        <source>&amp;Draw the variants on the charts</source>
        <translation>&amp;Kreslit varianty do grafů</translation>
    </message>
    <message>
        <source>Every variant with a solution on V(t), the trajectory and the other charts, coloured from the first value (dark) to the last (light)</source>
        <translation>Každá varianta s řešením ve V(t), trajektorii a dalších grafech, barevně od první hodnoty (tmavá) po poslední (světlá)</translation>
    </message>
    <message>
        <source>The number of the scenario to vary; each edit of the scenario solves every variant again</source>
        <translation>Číslo scénáře, které se mění; každá úprava scénáře znovu vyřeší všechny varianty</translation>
    </message>
    <message>
        <source>The colour of each variant on the charts: from the first value to the last</source>
        <translation>Barva každé varianty v grafech: od první hodnoty po poslední</translation>
    </message>
</context>
<context>
    <name>ascent::ui::TrajectoryChart</name>
    <message>
        <source>t = %1 s, h = %2 km</source>
        <translation>t = %1 s, h = %2 km</translation>
    </message>
    <message>
        <source>x = %1 km, h = %2 km</source>
        <translation>x = %1 km, h = %2 km</translation>
    </message>
    <message>
        <source>burnout %1: h = %2 km</source>
        <translation>dohoření %1. stupně: h = %2 km</translation>
    </message>
    <message>
        <source>burnout: h = %1 km</source>
        <translation>dohoření: h = %1 km</translation>
    </message>
    <message>
        <source>pitch-over at t = %1 s</source>
        <translation>manévr náklonu při t = %1 s</translation>
    </message>
    <message>
        <source>h_max = %1 km at t = %2 s</source>
        <translation>h_max = %1 km při t = %2 s</translation>
    </message>
    <message>
        <source>h_max = %1 km at x = %2 km</source>
        <translation>h_max = %1 km při x = %2 km</translation>
    </message>
    <message>
        <source>impact at t = %1 s</source>
        <translation>dopad při t = %1 s</translation>
    </message>
    <message>
        <source>impact at x = %1 km, t = %2 s</source>
        <translation>dopad při x = %1 km, t = %2 s</translation>
    </message>
    <message>
        <source>closed form: h_max = %1 km</source>
        <translation>analyticky: h_max = %1 km</translation>
    </message>
    <message>
        <source>Trajectory: %1</source>
        <translation>Trajektorie: %1</translation>
    </message>
    <message>
        <source>Trajectory of the closed form: altitude h over time t (%1)</source>
        <translation>Trajektorie z analytického řešení: výška h v závislosti na čase t (%1)</translation>
    </message>
    <message>
        <source>Trajectory of a vertical flight, which has no downrange: altitude h over time t</source>
        <translation>Trajektorie vertikálního letu bez vodorovné vzdálenosti: výška h v závislosti na čase t</translation>
    </message>
    <message>
        <source>Trajectory: altitude h over downrange x (4.49, 4.50)</source>
        <translation>Trajektorie: výška h v závislosti na vodorovné vzdálenosti x (4.49, 4.50)</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>čas t [s]</translation>
    </message>
    <message>
        <source>downrange x [km]</source>
        <translation>vodorovná vzdálenost x [km]</translation>
    </message>
    <message>
        <source>altitude h [km]</source>
        <translation>výška h [km]</translation>
    </message>
    <message>
        <source>numerical (4.55, 4.56)</source>
        <translation>numericky (4.55, 4.56)</translation>
    </message>
    <message>
        <source>closed form: vertical, no air (4.96–4.110)</source>
        <translation>analyticky: vertikální let bez atmosféry (4.96–4.110)</translation>
    </message>
    <message>
        <source>closed form: vertical ascent, x = 0</source>
        <translation>analyticky: vertikální vzlet, x = 0</translation>
    </message>
    <message>
        <source>edge of space, h = 100 km</source>
        <translation>hranice vesmíru, h = 100 km</translation>
    </message>
    <message>
        <source>burnout</source>
        <translation>dohoření</translation>
    </message>
    <message>
        <source>pitch-over</source>
        <translation>manévr náklonu</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>absolutní dostup h_max</translation>
    </message>
    <message>
        <source>impact</source>
        <translation>dopad</translation>
    </message>
    <message>
        <source>apogee, closed form</source>
        <translation>dostup, analyticky</translation>
    </message>
</context>
<context>
    <name>ascent::ui::VelocityAltitudeChart</name>
    <message>
        <source>t_f%1 = %2 s, V_f%1 = %3 m/s</source>
        <translation>t_f%1 = %2 s, V_f%1 = %3 m/s</translation>
    </message>
    <message>
        <source>h_f%1 = %2 km</source>
        <translation>h_f%1 = %2 km</translation>
    </message>
    <message>
        <source>h_max = %1 km at t = %2 s</source>
        <translation>h_max = %1 km při t = %2 s</translation>
    </message>
    <message>
        <source>stage (0 = coasting)</source>
        <translation>stupeň (0 = pasivní let)</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t), vertical ascent</source>
        <translation>Rychlost V(t) a výška h(t), vertikální vzlet</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — neaktuální: vstup obsahuje chybu</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>čas t [s]</translation>
    </message>
    <message>
        <source>velocity V [m/s]</source>
        <translation>rychlost V [m/s]</translation>
    </message>
    <message>
        <source>altitude h [km]</source>
        <translation>výška h [km]</translation>
    </message>
    <message>
        <source>coasting</source>
        <translation>pasivní</translation>
    </message>
    <message>
        <source>stage %1</source>
        <translation>%1. stupeň</translation>
    </message>
    <message>
        <source>powered</source>
        <translation>aktivní</translation>
    </message>
    <message>
        <source>V, %1</source>
        <translation>V, %1</translation>
    </message>
    <message>
        <source>h, %1</source>
        <translation>h, %1</translation>
    </message>
    <message>
        <source>burnout</source>
        <translation>dohoření</translation>
    </message>
    <message>
        <source>burnout altitude</source>
        <translation>výška h_f</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>dostup h_max</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t), closed form: vertical, no air, constant g_0 (the numerical flight is on the Trajectory tabs)</source>
        <translation>Rychlost V(t) a výška h(t), analyticky: vertikálně, bez atmosféry, konstantní g_0 (numerický let je na kartách trajektorie)</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t) need the mass flow ṁ_P of every stage</source>
        <translation>Rychlost V(t) a výška h(t) potřebují spotřebu pohonných látek ṁ_P každého stupně</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t) of a vertical ascent, closed form; the flight is a gravity turn (4.55, 4.56), see the Flight history tab</source>
        <translation>Rychlost V(t) a výška h(t) vertikálního vzletu, analyticky; let sám je gravitační obrat (4.55, 4.56), viz kartu Průběh letu</translation>
    </message>
    <message>
        <source>circular v_c = %1 m/s at the numerical h_f = %2 km</source>
        <translation>kruhová v_c = %1 m/s v numerické h_f = %2 km</translation>
    </message>
</context>
</TS>
