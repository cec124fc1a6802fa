<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>AtomicFile</name>
    <message>
        <source>%1: cannot be saved: %2</source>
        <translation>%1: cannot be saved: %2</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>the disk is full</translation>
    </message>
    <message>
        <source>the disk quota is used up</source>
        <translation>the disk quota is used up</translation>
    </message>
    <message>
        <source>the file would exceed the size limit of the process or file system</source>
        <translation>the file would exceed the size limit of the process or file system</translation>
    </message>
</context>
<context>
    <name>ChartExport</name>
    <message>
        <source>%1: exists and is not a folder</source>
        <translation>%1: exists and is not a folder</translation>
    </message>
    <message>
        <source>%1: the folder cannot be created</source>
        <translation>%1: the folder cannot be created</translation>
    </message>
    <message>
        <source>%1: the folder is not writable</source>
        <translation>%1: the folder is not writable</translation>
    </message>
    <message>
        <source>%1: the image cannot be encoded</source>
        <translation>%1: the image cannot be encoded</translation>
    </message>
    <message>
        <source>V(t) and h(t) need the propellant mass flow ṁ_P of every stage.</source>
        <translation>V(t) and h(t) need the propellant mass flow ṁ_P of every stage.</translation>
    </message>
    <message>
        <source>Staging needs two stages or more.</source>
        <translation>Staging needs two stages or more.</translation>
    </message>
    <message>
        <source>This chart needs the numerical flight: every stage needs its propellant mass flow ṁ_P.</source>
        <translation>This chart needs the numerical flight: every stage needs its propellant mass flow ṁ_P.</translation>
    </message>
    <message>
        <source>The flight conditions need an atmosphere (US 1976) along the flight, or a gravity turn.</source>
        <translation>The flight conditions need an atmosphere (US 1976) along the flight, or a gravity turn.</translation>
    </message>
    <message>
        <source>The flow regime needs an atmosphere (US 1976) along the flight.</source>
        <translation>The flow regime needs an atmosphere (US 1976) along the flight.</translation>
    </message>
    <message>
        <source>No stage gives a polar (k or C_L*).</source>
        <translation>No stage gives a polar (k or C_L*).</translation>
    </message>
    <message>
        <source>The orbit needs inverse-square gravity and a numerical flight that reaches its final burnout.</source>
        <translation>The orbit needs inverse-square gravity and a numerical flight that reaches its final burnout.</translation>
    </message>
    <message>
        <source>The results of a sweep are drawn from the sweep's variants.</source>
        <translation>The results of a sweep are drawn from the sweep's variants.</translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <source>Ascent: a calculator and plotter for the dynamics of rocket flight (chapter 4 of the textbook). Without options it opens the window.</source>
        <translation>Ascent: a calculator and plotter for the dynamics of rocket flight (chapter 4 of the textbook). Without options it opens the window.</translation>
    </message>
    <message>
        <source>List the built-in textbook examples.</source>
        <translation>List the built-in textbook examples.</translation>
    </message>
    <message>
        <source>Use the textbook example ID (4.1, 4.2, 4.3; 'all' with --export-charts).</source>
        <translation>Use the textbook example ID (4.1, 4.2, 4.3; 'all' with --export-charts).</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Use the scenario file FILE (JSON).</source>
        <translation>Use the scenario file FILE (JSON).</translation>
    </message>
    <message>
        <source>FILE</source>
        <translation>FILE</translation>
    </message>
    <message>
        <source>FORMAT</source>
        <translation>FORMAT</translation>
    </message>
    <message>
        <source>DIR</source>
        <translation>DIR</translation>
    </message>
    <message>
        <source>Size of exported charts in pixels (default 1200x800).</source>
        <translation>Size of exported charts in pixels (default 1200x800).</translation>
    </message>
    <message>
        <source>WxH</source>
        <translation>WxH</translation>
    </message>
    <message>
        <source>Language of the window, reports and charts: cs or en.</source>
        <translation>Language of the window, reports and charts: cs or en.</translation>
    </message>
    <message>
        <source>LANG</source>
        <translation>LANG</translation>
    </message>
    <message>
        <source>Render the whole window offscreen into the PNG file FILE, then exit.</source>
        <translation>Render the whole window offscreen into the PNG file FILE, then exit.</translation>
    </message>
    <message>
        <source>A scenario file to open.</source>
        <translation>A scenario file to open.</translation>
    </message>
    <message>
        <source>[file]</source>
        <translation>[file]</translation>
    </message>
    <message>
        <source>--language: must be cs or en, not '%1'</source>
        <translation>--language: must be cs or en, not '%1'</translation>
    </message>
    <message>
        <source>only one scenario file can be given, not %1</source>
        <translation>only one scenario file can be given, not %1</translation>
    </message>
    <message>
        <source>--example and a scenario file exclude each other</source>
        <translation>--example and a scenario file exclude each other</translation>
    </message>
    <message>
        <source>--scenario and a positional file exclude each other</source>
        <translation>--scenario and a positional file exclude each other</translation>
    </message>
    <message>
        <source>--example: unknown example '%1'; the examples are 4.1, 4.2 and 4.3</source>
        <translation>--example: unknown example '%1'; the examples are 4.1, 4.2 and 4.3</translation>
    </message>
    <message>
        <source>--example all goes only with --export-charts</source>
        <translation>--example all goes only with --export-charts</translation>
    </message>
    <message>
        <source>--size: must be WIDTHxHEIGHT in pixels, each from 16 to 10000, not '%1'</source>
        <translation>--size: must be WIDTHxHEIGHT in pixels, each from 16 to 10000, not '%1'</translation>
    </message>
    <message>
        <source>--export-charts needs --example or --scenario</source>
        <translation>--export-charts needs --example or --scenario</translation>
    </message>
    <message>
        <source>--report needs --example or --scenario</source>
        <translation>--report needs --example or --scenario</translation>
    </message>
    <message>
        <source>--size and --format go only with --export-charts or --screenshot</source>
        <translation>--size and --format go only with --export-charts or --screenshot</translation>
    </message>
    <message>
        <source>Export only these charts, by file name, separated by commas (e.g. velocity-altitude,staging).</source>
        <translation>Export only these charts, by file name, separated by commas (e.g. velocity-altitude,staging).</translation>
    </message>
    <message>
        <source>NAMES</source>
        <translation>NAMES</translation>
    </message>
    <message>
        <source>--charts: unknown chart '%1'; the charts are %2</source>
        <translation>--charts: unknown chart '%1'; the charts are %2</translation>
    </message>
    <message>
        <source>--charts goes only with --export-charts and names at least one chart</source>
        <translation>--charts goes only with --export-charts and names at least one chart</translation>
    </message>
    <message>
        <source>Write the charts that apply (or those of --charts) into DIR without a window, then exit.</source>
        <translation>Write the charts that apply (or those of --charts) into DIR without a window, then exit.</translation>
    </message>
    <message>
        <source>--%1: given more than once</source>
        <translation>--%1: given more than once</translation>
    </message>
    <message>
        <source>--list-examples goes only with --language, not with --%1</source>
        <translation>--list-examples goes only with --language, not with --%1</translation>
    </message>
    <message>
        <source>--screenshot and --%1 exclude each other</source>
        <translation>--screenshot and --%1 exclude each other</translation>
    </message>
    <message>
        <source>--format goes only with --export-charts; a screenshot is PNG, or BMP for a file name ending in .bmp</source>
        <translation>--format goes only with --export-charts; a screenshot is PNG, or BMP for a file name ending in .bmp</translation>
    </message>
    <message>
        <source>--list-examples goes only with --language, not with a scenario file</source>
        <translation>--list-examples goes only with --language, not with a scenario file</translation>
    </message>
    <message>
        <source>Write the worked solution into FILE, as HTML or PDF by its name's end (.html, .htm, .pdf), then exit; also with --report and --export-charts.</source>
        <translation>Write the worked solution into FILE, as HTML or PDF by its name's end (.html, .htm, .pdf), then exit; also with --report and --export-charts.</translation>
    </message>
    <message>
        <source>--worked-solution writes the page of one example or scenario, not of all</source>
        <translation>--worked-solution writes the page of one example or scenario, not of all</translation>
    </message>
    <message>
        <source>--worked-solution: the file's name must end in .html, .htm or .pdf, not '%1'</source>
        <translation>--worked-solution: the file's name must end in .html, .htm or .pdf, not '%1'</translation>
    </message>
    <message>
        <source>--worked-solution needs --example or --scenario</source>
        <translation>--worked-solution needs --example or --scenario</translation>
    </message>
    <message>
        <source>no display found; --report, --export-charts, --export-data and --worked-solution work without one</source>
        <translation>no display found; --report, --export-charts, --export-data and --worked-solution work without one</translation>
    </message>
    <message>
        <source>Print the report as json, text or csv (a row of the key results), then exit.</source>
        <translation>Print the report as json, text or csv (a row of the key results), then exit.</translation>
    </message>
    <message>
        <source>Format of exported charts: png, svg, csv (the same in every language: '.' decimals, ',' between fields) or csv-local (a spreadsheet's in the language of --language); default png.</source>
        <translation>Format of exported charts: png, svg, csv (the same in every language: '.' decimals, ',' between fields) or csv-local (a spreadsheet's in the language of --language); default png.</translation>
    </message>
    <message>
        <source>Write every sampled curve of the flight into FILE, a row per sample, as CSV or JSON by its name's end (.csv, .json), then exit; also with --report and --export-charts.</source>
        <translation>Write every sampled curve of the flight into FILE, a row per sample, as CSV or JSON by its name's end (.csv, .json), then exit; also with --report and --export-charts.</translation>
    </message>
    <message>
        <source>Solve the scenario for N values of one field from FROM to TO (PATH as in the scenario file, e.g. stages[0].structural_ratio) and add the results to the report (json or csv).</source>
        <translation>Solve the scenario for N values of one field from FROM to TO (PATH as in the scenario file, e.g. stages[0].structural_ratio) and add the results to the report (json or csv).</translation>
    </message>
    <message>
        <source>PATH=FROM:TO:N</source>
        <translation>PATH=FROM:TO:N</translation>
    </message>
    <message>
        <source>--export-data writes the flight of one example or scenario, not of all</source>
        <translation>--export-data writes the flight of one example or scenario, not of all</translation>
    </message>
    <message>
        <source>--sweep varies one example or scenario, not all</source>
        <translation>--sweep varies one example or scenario, not all</translation>
    </message>
    <message>
        <source>--format: must be png, svg, csv or csv-local, not '%1'</source>
        <translation>--format: must be png, svg, csv or csv-local, not '%1'</translation>
    </message>
    <message>
        <source>--report: must be json, text or csv, not '%1'</source>
        <translation>--report: must be json, text or csv, not '%1'</translation>
    </message>
    <message>
        <source>--export-data: the file's name must end in .csv or .json, not '%1'</source>
        <translation>--export-data: the file's name must end in .csv or .json, not '%1'</translation>
    </message>
    <message>
        <source>--export-data needs --example or --scenario</source>
        <translation>--export-data needs --example or --scenario</translation>
    </message>
    <message>
        <source>ID|FILE</source>
        <translation>ID|FILE</translation>
    </message>
    <message>
        <source>--compare needs the scenario to compare with as --example or --scenario</source>
        <translation>--compare needs the scenario to compare with as --example or --scenario</translation>
    </message>
    <message>
        <source>Compare the input with these scenarios (example ids or files; the files may also follow as further arguments): the report (json or csv) gets one entry per scenario, in order, and --export-charts draws them over the input's charts.</source>
        <translation>Compare the input with these scenarios (example ids or files; the files may also follow as further arguments): the report (json or csv) gets one entry per scenario, in order, and --export-charts draws them over the input's charts.</translation>
    </message>
    <message>
        <source>--compare goes with --report json or --report csv, or with --export-charts</source>
        <translation>--compare goes with --report json or --report csv, or with --export-charts</translation>
    </message>
    <message>
        <source>--compare goes only with --report json or csv and --export-charts</source>
        <translation>--compare goes only with --report json or csv and --export-charts</translation>
    </message>
    <message>
        <source>--compare compares one scenario with others, not --example all</source>
        <translation>--compare compares one scenario with others, not --example all</translation>
    </message>
    <message>
        <source>--sweep goes with --report json or --report csv, or with --export-charts</source>
        <translation>--sweep goes with --report json or --report csv, or with --export-charts</translation>
    </message>
</context>
<context>
    <name>Comparison</name>
    <message>
        <source>launch mass m_0</source>
        <translation>launch mass m_0</translation>
    </message>
    <message>
        <source>ideal velocity of the vehicle ΔV (4.13)</source>
        <translation>ideal velocity of the vehicle ΔV (4.13)</translation>
    </message>
    <message>
        <source>burnout altitude h_f</source>
        <translation>burnout altitude h_f</translation>
    </message>
    <message>
        <source>burnout time t_f</source>
        <translation>burnout time t_f</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>apogee h_max</translation>
    </message>
    <message>
        <source>time of the apogee</source>
        <translation>time of the apogee</translation>
    </message>
    <message>
        <source>gravity loss</source>
        <translation>gravity loss</translation>
    </message>
    <message>
        <source>drag loss</source>
        <translation>drag loss</translation>
    </message>
    <message>
        <source>steering loss</source>
        <translation>steering loss</translation>
    </message>
    <message>
        <source>maximum dynamic pressure q_max</source>
        <translation>maximum dynamic pressure q_max</translation>
    </message>
    <message>
        <source>ΔV at the optimum split of the stage masses</source>
        <translation>ΔV at the optimum split of the stage masses</translation>
    </message>
    <message>
        <source>stage 1's mass m_1 at the optimum split</source>
        <translation>stage 1's mass m_1 at the optimum split</translation>
    </message>
    <message>
        <source>numerical flight</source>
        <translation>numerical flight</translation>
    </message>
    <message>
        <source>closed form</source>
        <translation>closed form</translation>
    </message>
    <message>
        <source>run</source>
        <translation>run</translation>
    </message>
    <message>
        <source>numbers from</source>
        <translation>numbers from</translation>
    </message>
    <message>
        <source>difference to %1: %2</source>
        <translation>difference to %1: %2</translation>
    </message>
    <message>
        <source>error</source>
        <translation>error</translation>
    </message>
    <message>
        <source>burnout velocity V_f (4.100; with drag 4.70)</source>
        <translation>burnout velocity V_f (4.100; with drag 4.70)</translation>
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
        <translation>stage burning (0: none)</translation>
    </message>
    <message>
        <source>acceleration (F cos α − D)/m [m/s²]</source>
        <translation>acceleration (F cos α − D)/m [m/s²]</translation>
    </message>
    <message>
        <source>gravity loss so far ΔV_G [m/s]</source>
        <translation>gravity loss so far ΔV_G [m/s]</translation>
    </message>
    <message>
        <source>drag loss so far ΔV_D [m/s]</source>
        <translation>drag loss so far ΔV_D [m/s]</translation>
    </message>
    <message>
        <source>steering loss so far ΔV_C [m/s]</source>
        <translation>steering loss so far ΔV_C [m/s]</translation>
    </message>
</context>
<context>
    <name>Headless</name>
    <message>
        <source>%1: cannot be written</source>
        <translation>%1: cannot be written</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>warning: %1</translation>
    </message>
    <message>
        <source>%1: is a folder, not a file</source>
        <translation>%1: is a folder, not a file</translation>
    </message>
    <message>
        <source>%1: cannot be saved: its folder does not exist or is not writable</source>
        <translation>%1: cannot be saved: its folder does not exist or is not writable</translation>
    </message>
    <message>
        <source>scenario</source>
        <translation>scenario</translation>
    </message>
    <message>
        <source>Example %1</source>
        <translation>Example %1</translation>
    </message>
</context>
<context>
    <name>Messages</name>
    <message>
        <source>payload mass m_PL</source>
        <translation>payload mass m_PL</translation>
    </message>
    <message>
        <source>launch mass m_0</source>
        <translation>launch mass m_0</translation>
    </message>
    <message>
        <source>standard gravity g_0</source>
        <translation>standard gravity g_0</translation>
    </message>
    <message>
        <source>Earth radius r_z</source>
        <translation>Earth radius r_z</translation>
    </message>
    <message>
        <source>gravity model</source>
        <translation>gravity model</translation>
    </message>
    <message>
        <source>atmosphere model</source>
        <translation>atmosphere model</translation>
    </message>
    <message>
        <source>title</source>
        <translation>title</translation>
    </message>
    <message>
        <source>stages</source>
        <translation>stages</translation>
    </message>
    <message>
        <source>format version</source>
        <translation>format version</translation>
    </message>
    <message>
        <source>samples per curve</source>
        <translation>samples per curve</translation>
    </message>
    <message>
        <source>pitch-over</source>
        <translation>pitch-over</translation>
    </message>
    <message>
        <source>time t</source>
        <translation>time t</translation>
    </message>
    <message>
        <source>flight-path angle γ</source>
        <translation>flight-path angle γ</translation>
    </message>
    <message>
        <source>stage %1</source>
        <translation>stage %1</translation>
    </message>
    <message>
        <source>%1 of stage %2</source>
        <translation>%1 of stage %2</translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation>must be a finite number</translation>
    </message>
    <message>
        <source>must be greater than zero (got %1)</source>
        <translation>must be greater than zero (got %1)</translation>
    </message>
    <message>
        <source>must not be negative (got %1)</source>
        <translation>must not be negative (got %1)</translation>
    </message>
    <message>
        <source>must be at most %1 (got %2)</source>
        <translation>must be at most %1 (got %2)</translation>
    </message>
    <message>
        <source>must lie strictly between 0 and 1 (got %1)</source>
        <translation>must lie strictly between 0 and 1 (got %1)</translation>
    </message>
    <message>
        <source>must be less than the stage mass %1 kg (got %2 kg)</source>
        <translation>must be less than the stage mass %1 kg (got %2 kg)</translation>
    </message>
    <message>
        <source>must be greater than the payload mass %1 kg (got %2 kg)</source>
        <translation>must be greater than the payload mass %1 kg (got %2 kg)</translation>
    </message>
    <message>
        <source>is needed when the stage is given by its thrust</source>
        <translation>is needed when the stage is given by its thrust</translation>
    </message>
    <message>
        <source>does not lift off: thrust %1 N &lt; weight %2 N</source>
        <translation>does not lift off: thrust %1 N &lt; weight %2 N</translation>
    </message>
    <message>
        <source>the vehicle needs at least one stage</source>
        <translation>the vehicle needs at least one stage</translation>
    </message>
    <message numerus="yes">
        <source>at most %n stage(s) are supported</source>
        <translation>
            <numerusform>at most %n stage is supported</numerusform>
            <numerusform>at most %n stages are supported</numerusform>
        </translation>
    </message>
    <message>
        <source>is missing: give a stage as empty and propellant mass, or as stage mass and structural ratio</source>
        <translation>is missing: give a stage as empty and propellant mass, or as stage mass and structural ratio</translation>
    </message>
    <message>
        <source>conflicts with the other mass keys: give either empty and propellant mass, or stage mass and structural ratio</source>
        <translation>conflicts with the other mass keys: give either empty and propellant mass, or stage mass and structural ratio</translation>
    </message>
    <message>
        <source>goes only with a single stage given by its structural ratio</source>
        <translation>goes only with a single stage given by its structural ratio</translation>
    </message>
    <message>
        <source>must increase from row to row (got %1 after %2)</source>
        <translation>must increase from row to row (got %1 after %2)</translation>
    </message>
    <message>
        <source>%1 (%2): %3</source>
        <translation>%1 (%2): %3</translation>
    </message>
    <message>
        <source>angle of attack α</source>
        <translation>angle of attack α</translation>
    </message>
    <message>
        <source>must lie between −%1 and %1 (got %2)</source>
        <translation>must lie between −%1 and %1 (got %2)</translation>
    </message>
    <message>
        <source>conflicts: give the polar by induced_drag_factor k or by optimal_lift_coefficient C_L*, not both (4.39)</source>
        <translation>conflicts: give the polar by induced_drag_factor k or by optimal_lift_coefficient C_L*, not both (4.39)</translation>
    </message>
    <message>
        <source>is needed with the stage's lift and polar keys</source>
        <translation>is needed with the stage's lift and polar keys</translation>
    </message>
    <message>
        <source>needs a gravity turn (pitch_over): the vertical flight keeps α = 0</source>
        <translation>needs a gravity turn (pitch_over): the vertical flight keeps α = 0</translation>
    </message>
    <message>
        <source>gives I_sp = F / ṁ_P = %1 m/s, more than the largest %2 m/s: the thrust is too large for the mass flow, or the mass flow too small</source>
        <translation>gives I_sp = F / ṁ_P = %1 m/s, more than the largest %2 m/s: the thrust is too large for the mass flow, or the mass flow too small</translation>
    </message>
    <message>
        <source>gives the thrust F = I_sp · ṁ_P = %1 N, more than the largest %2 N: the mass flow is too large</source>
        <translation>gives the thrust F = I_sp · ṁ_P = %1 N, more than the largest %2 N: the mass flow is too large</translation>
    </message>
    <message>
        <source>has no effect: at t = %1 s the rocket is not climbing (it falls back or has landed), so the flight stays vertical</source>
        <translation>has no effect: at t = %1 s the rocket is not climbing (it falls back or has landed), so the flight stays vertical</translation>
    </message>
    <message>
        <source>payload ratio λ</source>
        <translation>payload ratio λ</translation>
    </message>
    <message>
        <source>%1 must be a finite number</source>
        <translation>%1 must be a finite number</translation>
    </message>
    <message>
        <source>%1 must be greater than zero; you entered %2</source>
        <translation>%1 must be greater than zero; you entered %2</translation>
    </message>
    <message>
        <source>%1 must not be negative; you entered %2</source>
        <translation>%1 must not be negative; you entered %2</translation>
    </message>
    <message>
        <source>%1 must be at most %2; you entered %3</source>
        <translation>%1 must be at most %2; you entered %3</translation>
    </message>
    <message>
        <source>%1 must lie between 0 and 1; you entered %2</source>
        <translation>%1 must lie between 0 and 1; you entered %2</translation>
    </message>
    <message>
        <source>%1 must be less than the stage mass, %2 kg; you entered %3 kg</source>
        <translation>%1 must be less than the stage mass, %2 kg; you entered %3 kg</translation>
    </message>
    <message>
        <source>%1 must be greater than the payload mass, %2 kg; you entered %3 kg</source>
        <translation>%1 must be greater than the payload mass, %2 kg; you entered %3 kg</translation>
    </message>
    <message>
        <source>%1 is required when the stage is given by its thrust</source>
        <translation>%1 is required when the stage is given by its thrust</translation>
    </message>
    <message>
        <source>The rocket does not lift off: the thrust of stage 1, %1 N, is less than its weight, %2 N</source>
        <translation>The rocket does not lift off: the thrust of stage 1, %1 N, is less than its weight, %2 N</translation>
    </message>
    <message>
        <source>The rocket needs at least one stage</source>
        <translation>The rocket needs at least one stage</translation>
    </message>
    <message numerus="yes">
        <source>The rocket can have at most %n stage(s)</source>
        <translation>
            <numerusform>The rocket can have at most %n stage(s)</numerusform>
            <numerusform>The rocket can have at most %n stage(s)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 is missing: give the empty mass m_E and the propellant mass m_P, or the stage mass m_i and the structural ratio ε</source>
        <translation>%1 is missing: give the empty mass m_E and the propellant mass m_P, or the stage mass m_i and the structural ratio ε</translation>
    </message>
    <message>
        <source>%1 conflicts with the other masses of the stage: give either m_E and m_P, or m_i and ε</source>
        <translation>%1 conflicts with the other masses of the stage: give either m_E and m_P, or m_i and ε</translation>
    </message>
    <message>
        <source>%1 is missing: give the specific impulse I_sp (in m/s or in s) or the thrust F</source>
        <translation>%1 is missing: give the specific impulse I_sp (in m/s or in s) or the thrust F</translation>
    </message>
    <message>
        <source>%1 can be given only for a single stage given by its structural ratio ε</source>
        <translation>%1 can be given only for a single stage given by its structural ratio ε</translation>
    </message>
    <message>
        <source>%1 must increase from row to row; you entered %2 after %3</source>
        <translation>%1 must increase from row to row; you entered %2 after %3</translation>
    </message>
    <message>
        <source>%1 must lie between −%2 and %2; you entered %3</source>
        <translation>%1 must lie between −%2 and %2; you entered %3</translation>
    </message>
    <message>
        <source>%1: give the polar either by k or by C_L*, not both (4.39)</source>
        <translation>%1: give the polar either by k or by C_L*, not both (4.39)</translation>
    </message>
    <message>
        <source>%1 is required by the other lift values of the stage</source>
        <translation>%1 is required by the other lift values of the stage</translation>
    </message>
    <message>
        <source>%1 needs a gravity turn: a vertical flight keeps α = 0</source>
        <translation>%1 needs a gravity turn: a vertical flight keeps α = 0</translation>
    </message>
    <message>
        <source>%1 gives I_sp = F / ṁ_P = %2 m/s, more than the largest %3 m/s: the thrust is too large for the mass flow, or the mass flow too small</source>
        <translation>%1 gives I_sp = F / ṁ_P = %2 m/s, more than the largest %3 m/s: the thrust is too large for the mass flow, or the mass flow too small</translation>
    </message>
    <message>
        <source>%1 gives the thrust F = I_sp · ṁ_P = %2 N, more than the largest %3 N: the mass flow is too large</source>
        <translation>%1 gives the thrust F = I_sp · ṁ_P = %2 N, more than the largest %3 N: the mass flow is too large</translation>
    </message>
    <message>
        <source>%1 has no effect: at t = %2 s the rocket is not climbing, so the flight stays vertical</source>
        <translation>%1 has no effect: at t = %2 s the rocket is not climbing, so the flight stays vertical</translation>
    </message>
    <message>
        <source>%1 is required</source>
        <translation>%1 is required</translation>
    </message>
    <message>
        <source>%1 must be a number; you entered “%2”</source>
        <translation>%1 must be a number; you entered “%2”</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Earth's curvature</source>
        <translation>Earth's curvature</translation>
    </message>
    <message>
        <source>launch site</source>
        <translation>launch site</translation>
    </message>
    <message>
        <source>launch site's latitude φ</source>
        <translation>launch site's latitude φ</translation>
    </message>
    <message>
        <source>launch azimuth A</source>
        <translation>launch azimuth A</translation>
    </message>
    <message>
        <source>duration of the pitch-over</source>
        <translation>duration of the pitch-over</translation>
    </message>
    <message>
        <source>is missing: give one of isp, isp_seconds or thrust (or isp_vacuum, isp_vacuum_seconds or vacuum_thrust)</source>
        <translation>is missing: give one of isp, isp_seconds or thrust (or isp_vacuum, isp_vacuum_seconds or vacuum_thrust)</translation>
    </message>
    <message>
        <source>conflicts: give only one of isp, isp_seconds, thrust, isp_vacuum, isp_vacuum_seconds or vacuum_thrust</source>
        <translation>conflicts: give only one of isp, isp_seconds, thrust, isp_vacuum, isp_vacuum_seconds or vacuum_thrust</translation>
    </message>
    <message>
        <source>goes only with an upper stage: the first stage ignites on the pad (got %1 s)</source>
        <translation>goes only with an upper stage: the first stage ignites on the pad (got %1 s)</translation>
    </message>
    <message>
        <source>is too short: at t = %1 s the thrust cannot turn the flight that fast, even at an angle of attack of 90°</source>
        <translation>is too short: at t = %1 s the thrust cannot turn the flight that fast, even at an angle of attack of 90°</translation>
    </message>
    <message>
        <source>%1: give only one of I_sp in m/s, I_sp in s or the thrust F, at sea level or in vacuum</source>
        <translation>%1: give only one of I_sp in m/s, I_sp in s or the thrust F, at sea level or in vacuum</translation>
    </message>
    <message>
        <source>%1 can be given only for an upper stage: the first stage ignites on the pad; you entered %2 s</source>
        <translation>%1 can be given only for an upper stage: the first stage ignites on the pad; you entered %2 s</translation>
    </message>
    <message>
        <source>The pitch-over is too fast for the rocket: at t = %1 s its thrust cannot turn the flight at that rate even at an angle of attack of 90°; give a longer duration of the pitch-over</source>
        <translation>The pitch-over is too fast for the rocket: at t = %1 s its thrust cannot turn the flight at that rate even at an angle of attack of 90°; give a longer duration of the pitch-over</translation>
    </message>
    <message>
        <source>is too long: the steered turn runs into a coast at t = %1 s, where no thrust can turn the flight</source>
        <translation>is too long: the steered turn runs into a coast at t = %1 s, where no thrust can turn the flight</translation>
    </message>
    <message>
        <source>is too long: after a coast of %2 s the vehicle is back on the ground %1 s after the stage below burns out (closed form)</source>
        <translation>is too long: after a coast of %2 s the vehicle is back on the ground %1 s after the stage below burns out (closed form)</translation>
    </message>
    <message>
        <source>The steered pitch-over lasts into a coast: at t = %1 s no engine burns to turn the flight; give a shorter duration of the pitch-over, ending before then</source>
        <translation>The steered pitch-over lasts into a coast: at t = %1 s no engine burns to turn the flight; give a shorter duration of the pitch-over, ending before then</translation>
    </message>
    <message>
        <source>%1 is too long: after a coast of %3 s the vehicle falls back to the ground %2 s after the stage below burns out, before this stage can lift it again; give a shorter coast</source>
        <translation>%1 is too long: after a coast of %3 s the vehicle falls back to the ground %2 s after the stage below burns out, before this stage can lift it again; give a shorter coast</translation>
    </message>
    <message>
        <source>is not given, yet the stage's propulsion is a vacuum figure: without it the thrust stays the vacuum thrust at every altitude (F = F_vac − p_a S_e)</source>
        <translation>is not given, yet the stage's propulsion is a vacuum figure: without it the thrust stays the vacuum thrust at every altitude (F = F_vac − p_a S_e)</translation>
    </message>
    <message>
        <source>%1 is not given, yet the stage's propulsion is a vacuum figure: its thrust stays the vacuum thrust at every altitude. Give S_e for the thrust to fall with the air's pressure (F = F_vac − p_a S_e).</source>
        <translation>%1 is not given, yet the stage's propulsion is a vacuum figure: its thrust stays the vacuum thrust at every altitude. Give S_e for the thrust to fall with the air's pressure (F = F_vac − p_a S_e).</translation>
    </message>
</context>
<context>
    <name>QCommandLineParser</name>
    <message>
        <source>Displays help on commandline options.</source>
        <translation>Displays help on commandline options.</translation>
    </message>
    <message>
        <source>Displays help including Qt specific options.</source>
        <translation>Displays help including Qt specific options.</translation>
    </message>
</context>
<context>
    <name>QuickReference</name>
    <message>
        <source>Motion of a body of variable mass</source>
        <translation>Motion of a body of variable mass</translation>
    </message>
    <message>
        <source>Meshchersky's equation</source>
        <translation>Meshchersky's equation</translation>
    </message>
    <message>
        <source>Tsiolkovsky's equation, ideal velocity of one stage</source>
        <translation>Tsiolkovsky's equation, ideal velocity of one stage</translation>
    </message>
    <message>
        <source>ideal velocity of n stages</source>
        <translation>ideal velocity of n stages</translation>
    </message>
    <message>
        <source>Thrust and impulse</source>
        <translation>Thrust and impulse</translation>
    </message>
    <message>
        <source>thrust</source>
        <translation>thrust</translation>
    </message>
    <message>
        <source>effective exhaust velocity</source>
        <translation>effective exhaust velocity</translation>
    </message>
    <message>
        <source>thrust with altitude</source>
        <translation>thrust with altitude</translation>
    </message>
    <message>
        <source>specific impulse</source>
        <translation>specific impulse</translation>
    </message>
    <message>
        <source>burn time</source>
        <translation>burn time</translation>
    </message>
    <message>
        <source>Aerodynamics</source>
        <translation>Aerodynamics</translation>
    </message>
    <message>
        <source>aerodynamic forces</source>
        <translation>aerodynamic forces</translation>
    </message>
    <message>
        <source>Mach number</source>
        <translation>Mach number</translation>
    </message>
    <message>
        <source>Reynolds number</source>
        <translation>Reynolds number</translation>
    </message>
    <message>
        <source>Knudsen number</source>
        <translation>Knudsen number</translation>
    </message>
    <message>
        <source>drag polar</source>
        <translation>drag polar</translation>
    </message>
    <message>
        <source>lift coefficient of the best glide</source>
        <translation>lift coefficient of the best glide</translation>
    </message>
    <message>
        <source>maximum lift-to-drag ratio</source>
        <translation>maximum lift-to-drag ratio</translation>
    </message>
    <message>
        <source>Equations of motion</source>
        <translation>Equations of motion</translation>
    </message>
    <message>
        <source>along the flight path</source>
        <translation>along the flight path</translation>
    </message>
    <message>
        <source>across the flight path</source>
        <translation>across the flight path</translation>
    </message>
    <message>
        <source>velocity with drag and gravity losses</source>
        <translation>velocity with drag and gravity losses</translation>
    </message>
    <message>
        <source>drag and gravity losses</source>
        <translation>drag and gravity losses</translation>
    </message>
    <message>
        <source>Mass structure</source>
        <translation>Mass structure</translation>
    </message>
    <message>
        <source>launch mass</source>
        <translation>launch mass</translation>
    </message>
    <message>
        <source>existence equation</source>
        <translation>existence equation</translation>
    </message>
    <message>
        <source>mass ratio</source>
        <translation>mass ratio</translation>
    </message>
    <message>
        <source>payload ratio</source>
        <translation>payload ratio</translation>
    </message>
    <message>
        <source>structural ratio</source>
        <translation>structural ratio</translation>
    </message>
    <message>
        <source>mass ratio from λ and ε</source>
        <translation>mass ratio from λ and ε</translation>
    </message>
    <message>
        <source>Fig. 4-11</source>
        <translation>Fig. 4-11</translation>
    </message>
    <message>
        <source>payload of a sub-rocket</source>
        <translation>payload of a sub-rocket</translation>
    </message>
    <message>
        <source>Vertical ascent, constant g</source>
        <translation>Vertical ascent, constant g</translation>
    </message>
    <message>
        <source>velocity</source>
        <translation>velocity</translation>
    </message>
    <message>
        <source>burnout velocity</source>
        <translation>burnout velocity</translation>
    </message>
    <message>
        <source>altitude</source>
        <translation>altitude</translation>
    </message>
    <message>
        <source>burnout altitude</source>
        <translation>burnout altitude</translation>
    </message>
    <message>
        <source>coasting flight</source>
        <translation>coasting flight</translation>
    </message>
    <message>
        <source>time of apogee</source>
        <translation>time of apogee</translation>
    </message>
    <message>
        <source>apogee (absolute ceiling)</source>
        <translation>apogee (absolute ceiling)</translation>
    </message>
    <message>
        <source>apogee by the energy method</source>
        <translation>apogee by the energy method</translation>
    </message>
    <message>
        <source>Equations of chapter 4</source>
        <translation>Equations of chapter 4</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>Example 4.1: single-stage sounding rocket, vertical ascent</source>
        <translation>Example 4.1: single-stage sounding rocket, vertical ascent</translation>
    </message>
    <message>
        <source>Example 4.2: two-stage sounding rocket, vertical ascent</source>
        <translation>Example 4.2: two-stage sounding rocket, vertical ascent</translation>
    </message>
    <message>
        <source>Example 4.3: one stage versus two stages</source>
        <translation>Example 4.3: one stage versus two stages</translation>
    </message>
    <message>
        <source>propellant mass</source>
        <translation>propellant mass</translation>
    </message>
    <message>
        <source>burn time</source>
        <translation>burn time</translation>
    </message>
    <message>
        <source>burnout velocity</source>
        <translation>burnout velocity</translation>
    </message>
    <message>
        <source>burnout mass</source>
        <translation>burnout mass</translation>
    </message>
    <message>
        <source>mass ratio</source>
        <translation>mass ratio</translation>
    </message>
    <message>
        <source>burnout altitude</source>
        <translation>burnout altitude</translation>
    </message>
    <message>
        <source>apogee (absolute ceiling)</source>
        <translation>apogee (absolute ceiling)</translation>
    </message>
    <message>
        <source>apogee by the energy method</source>
        <translation>apogee by the energy method</translation>
    </message>
    <message>
        <source>time of apogee</source>
        <translation>time of apogee</translation>
    </message>
    <message>
        <source>specific impulse of the stage</source>
        <translation>specific impulse of the stage</translation>
    </message>
    <message>
        <source>burn time of the stage</source>
        <translation>burn time of the stage</translation>
    </message>
    <message>
        <source>payload of the sub-rocket</source>
        <translation>payload of the sub-rocket</translation>
    </message>
    <message>
        <source>launch mass of the sub-rocket</source>
        <translation>launch mass of the sub-rocket</translation>
    </message>
    <message>
        <source>burnout velocity of the stage</source>
        <translation>burnout velocity of the stage</translation>
    </message>
    <message>
        <source>burnout altitude of the stage</source>
        <translation>burnout altitude of the stage</translation>
    </message>
    <message>
        <source>burnout velocity of the single stage</source>
        <translation>burnout velocity of the single stage</translation>
    </message>
    <message>
        <source>launch mass</source>
        <translation>launch mass</translation>
    </message>
    <message>
        <source>empty mass</source>
        <translation>empty mass</translation>
    </message>
    <message>
        <source>dimensionless empty mass</source>
        <translation>dimensionless empty mass</translation>
    </message>
    <message>
        <source>dimensionless propellant mass</source>
        <translation>dimensionless propellant mass</translation>
    </message>
    <message>
        <source>existence equation</source>
        <translation>existence equation</translation>
    </message>
    <message>
        <source>payload ratio</source>
        <translation>payload ratio</translation>
    </message>
    <message>
        <source>stage mass</source>
        <translation>stage mass</translation>
    </message>
    <message>
        <source>empty mass of the stage</source>
        <translation>empty mass of the stage</translation>
    </message>
    <message>
        <source>propellant mass of the stage</source>
        <translation>propellant mass of the stage</translation>
    </message>
    <message>
        <source>mass ratio of the stage</source>
        <translation>mass ratio of the stage</translation>
    </message>
    <message>
        <source>payload ratio of the stage</source>
        <translation>payload ratio of the stage</translation>
    </message>
    <message>
        <source>ideal velocity of the two stages</source>
        <translation>ideal velocity of the two stages</translation>
    </message>
    <message>
        <source>gain of two stages over one</source>
        <translation>gain of two stages over one</translation>
    </message>
    <message>
        <source>optimal mass of the second stage</source>
        <translation>optimal mass of the second stage</translation>
    </message>
    <message>
        <source>ideal velocity of the optimal split</source>
        <translation>ideal velocity of the optimal split</translation>
    </message>
    <message>
        <source>Ascent report</source>
        <translation>Ascent report</translation>
    </message>
    <message>
        <source>Gravity: %1</source>
        <translation>Gravity: %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>constant, g0 = %1 m/s²</source>
        <translation>constant, g0 = %1 m/s²</translation>
    </message>
    <message>
        <source>inverse square</source>
        <translation>inverse square</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Vehicle</translation>
    </message>
    <message>
        <source>launch mass m_0</source>
        <translation>launch mass m_0</translation>
    </message>
    <message>
        <source>payload mass m_PL</source>
        <translation>payload mass m_PL</translation>
    </message>
    <message>
        <source>final mass</source>
        <translation>final mass</translation>
    </message>
    <message>
        <source>ideal velocity ΔV (4.13)</source>
        <translation>ideal velocity ΔV (4.13)</translation>
    </message>
    <message>
        <source>burnout time t_f</source>
        <translation>burnout time t_f</translation>
    </message>
    <message>
        <source>burnout velocity V_f</source>
        <translation>burnout velocity V_f</translation>
    </message>
    <message>
        <source>burnout altitude h_f</source>
        <translation>burnout altitude h_f</translation>
    </message>
    <message>
        <source>apogee h_max, closed form (4.109)</source>
        <translation>apogee h_max, closed form (4.109)</translation>
    </message>
    <message>
        <source>apogee h_max, energy method (4.110)</source>
        <translation>apogee h_max, energy method (4.110)</translation>
    </message>
    <message>
        <source>time of apogee t_max</source>
        <translation>time of apogee t_max</translation>
    </message>
    <message>
        <source>gravity loss ΔV_G (4.72)</source>
        <translation>gravity loss ΔV_G (4.72)</translation>
    </message>
    <message>
        <source>drag loss ΔV_D (4.71)</source>
        <translation>drag loss ΔV_D (4.71)</translation>
    </message>
    <message>
        <source>Stage %1</source>
        <translation>Stage %1</translation>
    </message>
    <message>
        <source>launch mass of the sub-rocket m_0%1</source>
        <translation>launch mass of the sub-rocket m_0%1</translation>
    </message>
    <message>
        <source>empty mass m_E</source>
        <translation>empty mass m_E</translation>
    </message>
    <message>
        <source>propellant mass m_P</source>
        <translation>propellant mass m_P</translation>
    </message>
    <message>
        <source>payload of the sub-rocket m_PL (4.88)</source>
        <translation>payload of the sub-rocket m_PL (4.88)</translation>
    </message>
    <message>
        <source>burnout mass m_f</source>
        <translation>burnout mass m_f</translation>
    </message>
    <message>
        <source>mass ratio μ (4.76)</source>
        <translation>mass ratio μ (4.76)</translation>
    </message>
    <message>
        <source>payload ratio λ (4.78)</source>
        <translation>payload ratio λ (4.78)</translation>
    </message>
    <message>
        <source>structural ratio ε (4.82)</source>
        <translation>structural ratio ε (4.82)</translation>
    </message>
    <message>
        <source>specific impulse I_sp</source>
        <translation>specific impulse I_sp</translation>
    </message>
    <message>
        <source>thrust F</source>
        <translation>thrust F</translation>
    </message>
    <message>
        <source>mass flow ṁ_P</source>
        <translation>mass flow ṁ_P</translation>
    </message>
    <message>
        <source>burn time t_f (4.99)</source>
        <translation>burn time t_f (4.99)</translation>
    </message>
    <message>
        <source>thrust-to-weight at ignition</source>
        <translation>thrust-to-weight at ignition</translation>
    </message>
    <message>
        <source>ideal velocity (4.8)</source>
        <translation>ideal velocity (4.8)</translation>
    </message>
    <message>
        <source>Staging</source>
        <translation>Staging</translation>
    </message>
    <message>
        <source>the same masses as one stage</source>
        <translation>the same masses as one stage</translation>
    </message>
    <message>
        <source>optimal split</source>
        <translation>optimal split</translation>
    </message>
    <message>
        <source>optimal mass of stage %1</source>
        <translation>optimal mass of stage %1</translation>
    </message>
    <message>
        <source>Textbook check (printed / computed)</source>
        <translation>Textbook check (printed / computed)</translation>
    </message>
    <message>
        <source>agrees</source>
        <translation>agrees</translation>
    </message>
    <message>
        <source>DISAGREES</source>
        <translation>DISAGREES</translation>
    </message>
    <message>
        <source>Not printed in the book, computed here</source>
        <translation>Not printed in the book, computed here</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Warning: %1</translation>
    </message>
    <message>
        <source>Atmosphere: %1</source>
        <translation>Atmosphere: %1</translation>
    </message>
    <message>
        <source>US Standard Atmosphere 1976</source>
        <translation>US Standard Atmosphere 1976</translation>
    </message>
    <message>
        <source>drag</source>
        <translation>drag</translation>
    </message>
    <message>
        <source>inverse-square gravity</source>
        <translation>inverse-square gravity</translation>
    </message>
    <message>
        <source>thrust with altitude</source>
        <translation>thrust with altitude</translation>
    </message>
    <message>
        <source>gravity turn</source>
        <translation>gravity turn</translation>
    </message>
    <message>
        <source>Values from the numerical trajectory (%1)</source>
        <translation>Values from the numerical trajectory (%1)</translation>
    </message>
    <message>
        <source>Values from the closed form: vertical flight, constant g, no air</source>
        <translation>Values from the closed form: vertical flight, constant g, no air</translation>
    </message>
    <message>
        <source>apogee h_max, numerical</source>
        <translation>apogee h_max, numerical</translation>
    </message>
    <message>
        <source>steering loss ΔV_C</source>
        <translation>steering loss ΔV_C</translation>
    </message>
    <message>
        <source>Trajectory (numerical)</source>
        <translation>Trajectory (numerical)</translation>
    </message>
    <message>
        <source>max dynamic pressure q_max</source>
        <translation>max dynamic pressure q_max</translation>
    </message>
    <message>
        <source>time of max dynamic pressure</source>
        <translation>time of max dynamic pressure</translation>
    </message>
    <message>
        <source>altitude of max dynamic pressure</source>
        <translation>altitude of max dynamic pressure</translation>
    </message>
    <message>
        <source>max acceleration (F − D)/m</source>
        <translation>max acceleration (F − D)/m</translation>
    </message>
    <message>
        <source>max acceleration in multiples of g0</source>
        <translation>max acceleration in multiples of g0</translation>
    </message>
    <message>
        <source>burnout downrange</source>
        <translation>burnout downrange</translation>
    </message>
    <message>
        <source>burnout flight-path angle γ_f</source>
        <translation>burnout flight-path angle γ_f</translation>
    </message>
    <message>
        <source>apogee downrange</source>
        <translation>apogee downrange</translation>
    </message>
    <message>
        <source>impact time</source>
        <translation>impact time</translation>
    </message>
    <message>
        <source>impact downrange</source>
        <translation>impact downrange</translation>
    </message>
    <message>
        <source>no impact: the rocket escapes</source>
        <translation>no impact: the rocket escapes</translation>
    </message>
    <message>
        <source>no impact: without gravity nothing brings it back</source>
        <translation>no impact: without gravity nothing brings it back</translation>
    </message>
    <message>
        <source>the integration stopped early</source>
        <translation>the integration stopped early</translation>
    </message>
    <message>
        <source>velocity gained from the thrust at altitude (4.25)</source>
        <translation>velocity gained from the thrust at altitude (4.25)</translation>
    </message>
    <message>
        <source>Closed form / numerical</source>
        <translation>Closed form / numerical</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>apogee h_max</translation>
    </message>
    <message>
        <source>burnout velocity, closed form</source>
        <translation>burnout velocity, closed form</translation>
    </message>
    <message>
        <source>burnout altitude, closed form</source>
        <translation>burnout altitude, closed form</translation>
    </message>
    <message>
        <source>burnout velocity, numerical</source>
        <translation>burnout velocity, numerical</translation>
    </message>
    <message>
        <source>burnout altitude, numerical</source>
        <translation>burnout altitude, numerical</translation>
    </message>
    <message>
        <source>burnout flight-path angle, numerical</source>
        <translation>burnout flight-path angle, numerical</translation>
    </message>
    <message>
        <source>no impact within %1 h of coasting</source>
        <translation>no impact within %1 h of coasting</translation>
    </message>
    <message>
        <source>angle of attack α = %1°</source>
        <translation>angle of attack α = %1°</translation>
    </message>
    <message>
        <source>lift</source>
        <translation>lift</translation>
    </message>
    <message>
        <source>max acceleration |F + L + D|/m (4.60, 4.61)</source>
        <translation>max acceleration |F + L + D|/m (4.60, 4.61)</translation>
    </message>
    <message>
        <source>max lift L_max (4.27)</source>
        <translation>max lift L_max (4.27)</translation>
    </message>
    <message>
        <source>time of max lift</source>
        <translation>time of max lift</translation>
    </message>
    <message>
        <source>altitude of max lift</source>
        <translation>altitude of max lift</translation>
    </message>
    <message>
        <source>lift-to-drag ratio at burnout L/D (4.36)</source>
        <translation>lift-to-drag ratio at burnout L/D (4.36)</translation>
    </message>
    <message>
        <source>Example %1</source>
        <translation>Example %1</translation>
    </message>
    <message>
        <source>angle of attack α</source>
        <translation>angle of attack α</translation>
    </message>
    <message>
        <source>mass of the stages without the payload</source>
        <translation>mass of the stages without the payload</translation>
    </message>
    <message>
        <source>velocity during the burn</source>
        <translation>velocity during the burn</translation>
    </message>
    <message>
        <source>Erratum: the book prints %1 m, one digit wrong; the energy method gives exactly the %2 m of (4.109).</source>
        <translation>Erratum: the book prints %1 m, one digit wrong; the energy method gives exactly the %2 m of (4.109).</translation>
    </message>
    <message>
        <source>Erratum: the book's h₂(t) leaves out V_f1·(t − t_f1), the height the second stage gains from the velocity it starts with, and misplaces a bracket in step m); %1 m is what that flawed formula gives.</source>
        <translation>Erratum: the book's h₂(t) leaves out V_f1·(t − t_f1), the height the second stage gains from the velocity it starts with, and misplaces a bracket in step m); %1 m is what that flawed formula gives.</translation>
    </message>
    <message>
        <source>Erratum: step %1) computes the %2 %3 by (%4), which is another equation; it is (%5).</source>
        <translation>Erratum: step %1) computes the %2 %3 by (%4), which is another equation; it is (%5).</translation>
    </message>
    <message>
        <source>round Earth</source>
        <translation>round Earth</translation>
    </message>
    <message>
        <source>inertial velocity v</source>
        <translation>inertial velocity v</translation>
    </message>
    <message>
        <source>eccentricity e</source>
        <translation>eccentricity e</translation>
    </message>
    <message>
        <source>perigee altitude</source>
        <translation>perigee altitude</translation>
    </message>
    <message>
        <source>apogee altitude</source>
        <translation>apogee altitude</translation>
    </message>
    <message>
        <source>period</source>
        <translation>period</translation>
    </message>
    <message>
        <source>it escapes: the energy is positive</source>
        <translation>it escapes: the energy is positive</translation>
    </message>
    <message>
        <source>it reaches orbit: the perigee is above %1 km</source>
        <translation>it reaches orbit: the perigee is above %1 km</translation>
    </message>
    <message>
        <source>it does not reach orbit: the perigee is below %1 km</source>
        <translation>it does not reach orbit: the perigee is below %1 km</translation>
    </message>
    <message>
        <source>Orbit at burnout (two bodies, GM = g0 R², the Earth's rotation added)</source>
        <translation>Orbit at burnout (two bodies, GM = g0 R², the Earth's rotation added)</translation>
    </message>
    <message>
        <source>circular velocity √(GM/r) at burnout</source>
        <translation>circular velocity √(GM/r) at burnout</translation>
    </message>
    <message>
        <source>the numerical flight, over an Earth that does not turn, comes down at t = %1 s: the Earth's rotation added here is what keeps the vehicle up</source>
        <translation>the numerical flight, over an Earth that does not turn, comes down at t = %1 s: the Earth's rotation added here is what keeps the vehicle up</translation>
    </message>
    <message>
        <source>gravity turn after a steered pitch-over</source>
        <translation>gravity turn after a steered pitch-over</translation>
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
        <translation>a boolean</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>a number</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>a string</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>an array</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>an object</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nothing</translation>
    </message>
    <message>
        <source>must be a number, not %1</source>
        <translation>must be a number, not %1</translation>
    </message>
    <message>
        <source>must be a string, not %1</source>
        <translation>must be a string, not %1</translation>
    </message>
    <message>
        <source>%1: unknown key, ignored</source>
        <translation>%1: unknown key, ignored</translation>
    </message>
    <message>
        <source>must be an object, not %1</source>
        <translation>must be an object, not %1</translation>
    </message>
    <message>
        <source>must be a pair [Mach, C_D]</source>
        <translation>must be a pair [Mach, C_D]</translation>
    </message>
    <message>
        <source>must have at least one row</source>
        <translation>must have at least one row</translation>
    </message>
    <message>
        <source>must be a whole number from 1</source>
        <translation>must be a whole number from 1</translation>
    </message>
    <message>
        <source>is %1, newer than this version of Ascent reads (%2)</source>
        <translation>is %1, newer than this version of Ascent reads (%2)</translation>
    </message>
    <message>
        <source>must be "constant", "none" or "inverse_square", not "%1"</source>
        <translation>must be "constant", "none" or "inverse_square", not "%1"</translation>
    </message>
    <message>
        <source>must be "us1976" or "none", not "%1"</source>
        <translation>must be "us1976" or "none", not "%1"</translation>
    </message>
    <message>
        <source>is missing</source>
        <translation>is missing</translation>
    </message>
    <message>
        <source>must be a whole number from 2 to 100000</source>
        <translation>must be a whole number from 2 to 100000</translation>
    </message>
    <message>
        <source>must be an array, not %1</source>
        <translation>must be an array, not %1</translation>
    </message>
    <message>
        <source>the file is larger than %1 KiB</source>
        <translation>the file is larger than %1 KiB</translation>
    </message>
    <message>
        <source>the file is not UTF-8 text</source>
        <translation>the file is not UTF-8 text</translation>
    </message>
    <message>
        <source>line %1, column %2: invalid JSON: %3</source>
        <translation>line %1, column %2: invalid JSON: %3</translation>
    </message>
    <message>
        <source>the file must hold one JSON object</source>
        <translation>the file must hold one JSON object</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: no such file</translation>
    </message>
    <message>
        <source>%1: is a folder, not a scenario file</source>
        <translation>%1: is a folder, not a scenario file</translation>
    </message>
    <message>
        <source>%1: the file is larger than %2 KiB</source>
        <translation>%1: the file is larger than %2 KiB</translation>
    </message>
    <message>
        <source>%1: cannot be read: %2</source>
        <translation>%1: cannot be read: %2</translation>
    </message>
    <message>
        <source>has a title with no language code</source>
        <translation>has a title with no language code</translation>
    </message>
    <message>
        <source>standard input: cannot be read: %1</source>
        <translation>standard input: cannot be read: %1</translation>
    </message>
    <message>
        <source>standard input: larger than %1 KiB</source>
        <translation>standard input: larger than %1 KiB</translation>
    </message>
    <message>
        <source>standard input</source>
        <translation>standard input</translation>
    </message>
    <message>
        <source>%1: is not a regular file (a pipe or a device); '-' reads standard input</source>
        <translation>%1: is not a regular file (a pipe or a device); '-' reads standard input</translation>
    </message>
    <message>
        <source>must be true or false, not %1</source>
        <translation>must be true or false, not %1</translation>
    </message>
    <message>
        <source>holds %1 runs; at most %2 can be pinned</source>
        <translation>holds %1 runs; at most %2 can be pinned</translation>
    </message>
    <message>
        <source>a pinned run cannot hold pinned runs of its own</source>
        <translation>a pinned run cannot hold pinned runs of its own</translation>
    </message>
</context>
<context>
    <name>StageField</name>
    <message>
        <source>empty mass m_E</source>
        <translation>empty mass m_E</translation>
    </message>
    <message>
        <source>m_E (kg)</source>
        <translation>m_E (kg)</translation>
    </message>
    <message>
        <source>Empty mass m_E of the stage in kg: structure, tanks and engines, (4.73)</source>
        <translation>Empty mass m_E of the stage in kg: structure, tanks and engines, (4.73)</translation>
    </message>
    <message>
        <source>empty mass m_E in kilograms</source>
        <translation>empty mass m_E in kilograms</translation>
    </message>
    <message>
        <source>propellant mass m_P</source>
        <translation>propellant mass m_P</translation>
    </message>
    <message>
        <source>m_P (kg)</source>
        <translation>m_P (kg)</translation>
    </message>
    <message>
        <source>Propellant mass m_P of the stage in kg, (4.73)</source>
        <translation>Propellant mass m_P of the stage in kg, (4.73)</translation>
    </message>
    <message>
        <source>propellant mass m_P in kilograms</source>
        <translation>propellant mass m_P in kilograms</translation>
    </message>
    <message>
        <source>stage mass m_i</source>
        <translation>stage mass m_i</translation>
    </message>
    <message>
        <source>m_i (kg)</source>
        <translation>m_i (kg)</translation>
    </message>
    <message>
        <source>Stage mass m_i = m_E + m_P in kg, without what the stage carries, (4.88)</source>
        <translation>Stage mass m_i = m_E + m_P in kg, without what the stage carries, (4.88)</translation>
    </message>
    <message>
        <source>stage mass m_i in kilograms</source>
        <translation>stage mass m_i in kilograms</translation>
    </message>
    <message>
        <source>structural ratio ε</source>
        <translation>structural ratio ε</translation>
    </message>
    <message>
        <source>ε</source>
        <translation>ε</translation>
    </message>
    <message>
        <source>Structural ratio ε = m_E / (m_E + m_P), between 0 and 1, (4.82)</source>
        <translation>Structural ratio ε = m_E / (m_E + m_P), between 0 and 1, (4.82)</translation>
    </message>
    <message>
        <source>specific impulse I_sp</source>
        <translation>specific impulse I_sp</translation>
    </message>
    <message>
        <source>I_sp (m/s)</source>
        <translation>I_sp (m/s)</translation>
    </message>
    <message>
        <source>Specific impulse I_sp = W_ef in m/s, the effective exhaust velocity, (4.66)</source>
        <translation>Specific impulse I_sp = W_ef in m/s, the effective exhaust velocity, (4.66)</translation>
    </message>
    <message>
        <source>specific impulse I_sp in metres per second</source>
        <translation>specific impulse I_sp in metres per second</translation>
    </message>
    <message>
        <source>specific impulse I_sp in seconds</source>
        <translation>specific impulse I_sp in seconds</translation>
    </message>
    <message>
        <source>I_sp (s)</source>
        <translation>I_sp (s)</translation>
    </message>
    <message>
        <source>Specific impulse I_sp in seconds: I_sp [s] = I_sp [m/s] / g_0</source>
        <translation>Specific impulse I_sp in seconds: I_sp [s] = I_sp [m/s] / g_0</translation>
    </message>
    <message>
        <source>thrust F</source>
        <translation>thrust F</translation>
    </message>
    <message>
        <source>F (N)</source>
        <translation>F (N)</translation>
    </message>
    <message>
        <source>Thrust F in N; with the mass flow it gives I_sp = F / ṁ_P, (4.65)</source>
        <translation>Thrust F in N; with the mass flow it gives I_sp = F / ṁ_P, (4.65)</translation>
    </message>
    <message>
        <source>thrust F in newtons</source>
        <translation>thrust F in newtons</translation>
    </message>
    <message>
        <source>propellant mass flow ṁ_P</source>
        <translation>propellant mass flow ṁ_P</translation>
    </message>
    <message>
        <source>ṁ_P (kg/s)</source>
        <translation>ṁ_P (kg/s)</translation>
    </message>
    <message>
        <source>Propellant mass flow ṁ_P in kg/s; it gives the burn time t_f = m_P / ṁ_P, (4.99). Leave it empty for the ideal velocity only.</source>
        <translation>Propellant mass flow ṁ_P in kg/s; it gives the burn time t_f = m_P / ṁ_P, (4.99). Leave it empty for the ideal velocity only.</translation>
    </message>
    <message>
        <source>propellant mass flow ṁ_P in kilograms per second</source>
        <translation>propellant mass flow ṁ_P in kilograms per second</translation>
    </message>
    <message>
        <source>drag coefficient C_D</source>
        <translation>drag coefficient C_D</translation>
    </message>
    <message>
        <source>C_D</source>
        <translation>C_D</translation>
    </message>
    <message>
        <source>Drag coefficient C_D of the stage, dimensionless: the drag D = C_D · ½ ρ V² S, (4.28). With the reference area and the US 1976 atmosphere it slows the numerical flight; empty for no drag.</source>
        <translation>Drag coefficient C_D of the stage, dimensionless: the drag D = C_D · ½ ρ V² S, (4.28). With the reference area and the US 1976 atmosphere it slows the numerical flight; empty for no drag.</translation>
    </message>
    <message>
        <source>reference area S</source>
        <translation>reference area S</translation>
    </message>
    <message>
        <source>S (m²)</source>
        <translation>S (m²)</translation>
    </message>
    <message>
        <source>Reference area S of the stage in m², the area C_D refers to (usually the cross-section), (4.28); empty for no drag</source>
        <translation>Reference area S of the stage in m², the area C_D refers to (usually the cross-section), (4.28); empty for no drag</translation>
    </message>
    <message>
        <source>reference area S in square metres</source>
        <translation>reference area S in square metres</translation>
    </message>
    <message>
        <source>nozzle exit area S_e</source>
        <translation>nozzle exit area S_e</translation>
    </message>
    <message>
        <source>S_e (m²)</source>
        <translation>S_e (m²)</translation>
    </message>
    <message>
        <source>Nozzle exit area S_e of the stage in m²: with the US 1976 atmosphere the thrust grows with altitude, F = F_0 + S_e (p_0 − p_a), (4.23–4.25), and the thrust or I_sp given is the sea-level one; empty for a thrust that does not depend on altitude</source>
        <translation>Nozzle exit area S_e of the stage in m²: with the US 1976 atmosphere the thrust grows with altitude, F = F_0 + S_e (p_0 − p_a), (4.23–4.25), and the thrust or I_sp given is the sea-level one; empty for a thrust that does not depend on altitude</translation>
    </message>
    <message>
        <source>nozzle exit area S_e in square metres</source>
        <translation>nozzle exit area S_e in square metres</translation>
    </message>
    <message>
        <source>induced-drag factor k</source>
        <translation>induced-drag factor k</translation>
    </message>
    <message>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <source>Induced-drag factor k of the stage's analytic polar C_D = C_D0 + k C_L², (4.35), 0 or more; the stage's C_D is then C_D0. Give k or C_L*, not both; empty for no polar.</source>
        <translation>Induced-drag factor k of the stage's analytic polar C_D = C_D0 + k C_L², (4.35), 0 or more; the stage's C_D is then C_D0. Give k or C_L*, not both; empty for no polar.</translation>
    </message>
    <message>
        <source>lift coefficient of maximum C_L/C_D, C_L*</source>
        <translation>lift coefficient of maximum C_L/C_D, C_L*</translation>
    </message>
    <message>
        <source>C_L*</source>
        <translation>C_L*</translation>
    </message>
    <message>
        <source>Lift coefficient C_L* of maximum lift-to-drag ratio, greater than 0: the polar's k = C_D0 / C_L*², (4.38, 4.39). Give C_L* or k, not both; empty for no polar.</source>
        <translation>Lift coefficient C_L* of maximum lift-to-drag ratio, greater than 0: the polar's k = C_D0 / C_L*², (4.38, 4.39). Give C_L* or k, not both; empty for no polar.</translation>
    </message>
    <message>
        <source>lift coefficient of maximum lift-to-drag ratio C_L*</source>
        <translation>lift coefficient of maximum lift-to-drag ratio C_L*</translation>
    </message>
    <message>
        <source>lift-curve slope C_L^α</source>
        <translation>lift-curve slope C_L^α</translation>
    </message>
    <message>
        <source>C_L^α (1/rad)</source>
        <translation>C_L^α (1/rad)</translation>
    </message>
    <message>
        <source>Lift-curve slope C_L^α of the stage in 1/rad: C_L = C_L^α · α below Mach 5, and the lift L = C_L · ½ ρ V² S, (4.27). Needs k or C_L*; empty for no lift.</source>
        <translation>Lift-curve slope C_L^α of the stage in 1/rad: C_L = C_L^α · α below Mach 5, and the lift L = C_L · ½ ρ V² S, (4.27). Needs k or C_L*; empty for no lift.</translation>
    </message>
    <message>
        <source>lift-curve slope C_L^α in 1/rad</source>
        <translation>lift-curve slope C_L^α in 1/rad</translation>
    </message>
    <message>
        <source>hypersonic lift constant A</source>
        <translation>hypersonic lift constant A</translation>
    </message>
    <message>
        <source>A (M ≥ 5)</source>
        <translation>A (M ≥ 5)</translation>
    </message>
    <message>
        <source>Hypersonic lift constant A: from Mach 5 on, C_L = A sin²α cos²α, (4.45). Goes with B; empty for the polar at every speed.</source>
        <translation>Hypersonic lift constant A: from Mach 5 on, C_L = A sin²α cos²α, (4.45). Goes with B; empty for the polar at every speed.</translation>
    </message>
    <message>
        <source>hypersonic drag constant B</source>
        <translation>hypersonic drag constant B</translation>
    </message>
    <message>
        <source>B (M ≥ 5)</source>
        <translation>B (M ≥ 5)</translation>
    </message>
    <message>
        <source>Hypersonic drag constant B: from Mach 5 on, C_D = C_D0 + B |sin α|³, (4.46). Goes with A; empty for the polar at every speed.</source>
        <translation>Hypersonic drag constant B: from Mach 5 on, C_D = C_D0 + B |sin α|³, (4.46). Goes with A; empty for the polar at every speed.</translation>
    </message>
    <message>
        <source>Stage %1: %2</source>
        <translation>Stage %1: %2</translation>
    </message>
    <message>
        <source>vacuum specific impulse I_sp,vac</source>
        <translation>vacuum specific impulse I_sp,vac</translation>
    </message>
    <message>
        <source>I_sp,vac (m/s)</source>
        <translation>I_sp,vac (m/s)</translation>
    </message>
    <message>
        <source>Vacuum specific impulse I_sp,vac in m/s: with the nozzle exit area and the US 1976 atmosphere the thrust is F = I_sp,vac ṁ_P − p_a S_e, (4.18–4.25); in vacuum, and in the closed form, it is I_sp,vac ṁ_P</source>
        <translation>Vacuum specific impulse I_sp,vac in m/s: with the nozzle exit area and the US 1976 atmosphere the thrust is F = I_sp,vac ṁ_P − p_a S_e, (4.18–4.25); in vacuum, and in the closed form, it is I_sp,vac ṁ_P</translation>
    </message>
    <message>
        <source>vacuum specific impulse in metres per second</source>
        <translation>vacuum specific impulse in metres per second</translation>
    </message>
    <message>
        <source>vacuum specific impulse I_sp,vac in seconds</source>
        <translation>vacuum specific impulse I_sp,vac in seconds</translation>
    </message>
    <message>
        <source>I_sp,vac (s)</source>
        <translation>I_sp,vac (s)</translation>
    </message>
    <message>
        <source>Vacuum specific impulse I_sp,vac in seconds, I_sp,vac [s] = I_sp,vac [m/s] / g_0: with the nozzle exit area and the US 1976 atmosphere the thrust is F = I_sp,vac ṁ_P − p_a S_e, (4.18–4.25)</source>
        <translation>Vacuum specific impulse I_sp,vac in seconds, I_sp,vac [s] = I_sp,vac [m/s] / g_0: with the nozzle exit area and the US 1976 atmosphere the thrust is F = I_sp,vac ṁ_P − p_a S_e, (4.18–4.25)</translation>
    </message>
    <message>
        <source>vacuum specific impulse in seconds</source>
        <translation>vacuum specific impulse in seconds</translation>
    </message>
    <message>
        <source>vacuum thrust F_vac</source>
        <translation>vacuum thrust F_vac</translation>
    </message>
    <message>
        <source>F_vac (N)</source>
        <translation>F_vac (N)</translation>
    </message>
    <message>
        <source>Vacuum thrust F_vac in N; with the mass flow it gives I_sp,vac = F_vac / ṁ_P. With the nozzle exit area and the US 1976 atmosphere the thrust is F = F_vac − p_a S_e, (4.18–4.25)</source>
        <translation>Vacuum thrust F_vac in N; with the mass flow it gives I_sp,vac = F_vac / ṁ_P. With the nozzle exit area and the US 1976 atmosphere the thrust is F = F_vac − p_a S_e, (4.18–4.25)</translation>
    </message>
    <message>
        <source>vacuum thrust in newtons</source>
        <translation>vacuum thrust in newtons</translation>
    </message>
    <message>
        <source>coast before ignition t_c</source>
        <translation>coast before ignition t_c</translation>
    </message>
    <message>
        <source>coast t_c (s)</source>
        <translation>coast t_c (s)</translation>
    </message>
    <message>
        <source>Coast before ignition t_c in s: after the stage below burns out and drops away, the rest of the vehicle coasts this long, (4.105–4.107), before this stage ignites; empty or 0 for an ignition at once. Not for the first stage.</source>
        <translation>Coast before ignition t_c in s: after the stage below burns out and drops away, the rest of the vehicle coasts this long, (4.105–4.107), before this stage ignites; empty or 0 for an ignition at once. Not for the first stage.</translation>
    </message>
    <message>
        <source>coast before ignition in seconds</source>
        <translation>coast before ignition in seconds</translation>
    </message>
</context>
<context>
    <name>Sweep</name>
    <message>
        <source>parameter</source>
        <translation>parameter</translation>
    </message>
    <message>
        <source>value</source>
        <translation>value</translation>
    </message>
    <message>
        <source>error</source>
        <translation>error</translation>
    </message>
    <message>
        <source>--sweep: must be PATH=FROM:TO:N, not '%1'</source>
        <translation>--sweep: must be PATH=FROM:TO:N, not '%1'</translation>
    </message>
    <message>
        <source>--sweep: FROM must be a number, not '%1'</source>
        <translation>--sweep: FROM must be a number, not '%1'</translation>
    </message>
    <message>
        <source>--sweep: TO must be a number, not '%1'</source>
        <translation>--sweep: TO must be a number, not '%1'</translation>
    </message>
    <message>
        <source>--sweep: N must be a whole number from %1 to %2, not '%3'</source>
        <translation>--sweep: N must be a whole number from %1 to %2, not '%3'</translation>
    </message>
    <message>
        <source>--sweep: FROM and TO must differ (both are %1)</source>
        <translation>--sweep: FROM and TO must differ (both are %1)</translation>
    </message>
    <message>
        <source>%1 is not a number in this scenario's file</source>
        <translation>%1 is not a number in this scenario's file</translation>
    </message>
    <message>
        <source>%1 is not a field of this scenario's file; its numbers are %2</source>
        <translation>%1 is not a field of this scenario's file; its numbers are %2</translation>
    </message>
    <message>
        <source>payload mass</source>
        <translation>payload mass</translation>
    </message>
    <message>
        <source>launch mass</source>
        <translation>launch mass</translation>
    </message>
    <message>
        <source>standard gravity</source>
        <translation>standard gravity</translation>
    </message>
    <message>
        <source>Earth radius</source>
        <translation>Earth radius</translation>
    </message>
    <message>
        <source>pitch-over time</source>
        <translation>pitch-over time</translation>
    </message>
    <message>
        <source>flight-path angle after the pitch-over</source>
        <translation>flight-path angle after the pitch-over</translation>
    </message>
    <message>
        <source>duration of the pitch-over</source>
        <translation>duration of the pitch-over</translation>
    </message>
    <message>
        <source>angle of attack</source>
        <translation>angle of attack</translation>
    </message>
    <message>
        <source>latitude of the launch site</source>
        <translation>latitude of the launch site</translation>
    </message>
    <message>
        <source>launch azimuth</source>
        <translation>launch azimuth</translation>
    </message>
    <message>
        <source>%1 %2 [%3]</source>
        <translation>%1 %2 [%3]</translation>
    </message>
    <message>
        <source>stage %1: %2</source>
        <translation>stage %1: %2</translation>
    </message>
    <message>
        <source>%1 (stage %2)</source>
        <translation>%1 (stage %2)</translation>
    </message>
</context>
<context>
    <name>WorkedSolution</name>
    <message>
        <source>Given</source>
        <translation>Given</translation>
    </message>
    <message>
        <source>no gravity (g = 0): the ideal velocity only</source>
        <translation>no gravity (g = 0): the ideal velocity only</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>stage</translation>
    </message>
    <message>
        <source>Solution</source>
        <translation>Solution</translation>
    </message>
    <message>
        <source>Propellant mass</source>
        <translation>Propellant mass</translation>
    </message>
    <message>
        <source>Burn time</source>
        <translation>Burn time</translation>
    </message>
    <message>
        <source>Burnout velocity</source>
        <translation>Burnout velocity</translation>
    </message>
    <message>
        <source>Ideal velocity (no losses)</source>
        <translation>Ideal velocity (no losses)</translation>
    </message>
    <message>
        <source>Burnout mass</source>
        <translation>Burnout mass</translation>
    </message>
    <message>
        <source>Mass ratio</source>
        <translation>Mass ratio</translation>
    </message>
    <message>
        <source>Burnout altitude</source>
        <translation>Burnout altitude</translation>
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
        <translation>Without gravity the rocket keeps its burnout velocity: there is no apogee.</translation>
    </message>
    <message>
        <source>check by the energy method (4.110):</source>
        <translation>check by the energy method (4.110):</translation>
    </message>
    <message>
        <source>Apogee (absolute ceiling)</source>
        <translation>Apogee (absolute ceiling)</translation>
    </message>
    <message>
        <source>Time of apogee</source>
        <translation>Time of apogee</translation>
    </message>
    <message>
        <source>Payload of each sub-rocket: everything above its stage</source>
        <translation>Payload of each sub-rocket: everything above its stage</translation>
    </message>
    <message>
        <source>check: μ&lt;sub&gt;i&lt;/sub&gt; = (1 + λ&lt;sub&gt;i&lt;/sub&gt;) / (ε&lt;sub&gt;i&lt;/sub&gt; + λ&lt;sub&gt;i&lt;/sub&gt;) (4.95)</source>
        <translation>check: μ&lt;sub&gt;i&lt;/sub&gt; = (1 + λ&lt;sub&gt;i&lt;/sub&gt;) / (ε&lt;sub&gt;i&lt;/sub&gt; + λ&lt;sub&gt;i&lt;/sub&gt;) (4.95)</translation>
    </message>
    <message>
        <source>the gravity loss is ΔV − V&lt;sub&gt;f&lt;/sub&gt; = %1 (4.72)</source>
        <translation>the gravity loss is ΔV − V&lt;sub&gt;f&lt;/sub&gt; = %1 (4.72)</translation>
    </message>
    <message>
        <source>Ideal velocity of the stages together (no gravity, no drag)</source>
        <translation>Ideal velocity of the stages together (no gravity, no drag)</translation>
    </message>
    <message>
        <source>The same masses as a single stage</source>
        <translation>The same masses as a single stage</translation>
    </message>
    <message>
        <source>Optimal split between the stages</source>
        <translation>Optimal split between the stages</translation>
    </message>
    <message>
        <source>Specific impulse of each stage</source>
        <translation>Specific impulse of each stage</translation>
    </message>
    <message>
        <source>Burn time of each stage</source>
        <translation>Burn time of each stage</translation>
    </message>
    <message>
        <source>Velocity during the burn of stage %1</source>
        <translation>Velocity during the burn of stage %1</translation>
    </message>
    <message>
        <source>Burnout velocity of stage %1</source>
        <translation>Burnout velocity of stage %1</translation>
    </message>
    <message>
        <source>Velocity during the powered flight</source>
        <translation>Velocity during the powered flight</translation>
    </message>
    <message>
        <source>from the formulas above:</source>
        <translation>from the formulas above:</translation>
    </message>
    <message>
        <source>Altitude during the burn of stage %1</source>
        <translation>Altitude during the burn of stage %1</translation>
    </message>
    <message>
        <source>The term %1 is the height the stage gains from the velocity it starts with.</source>
        <translation>The term %1 is the height the stage gains from the velocity it starts with.</translation>
    </message>
    <message>
        <source>Burnout altitude of stage %1</source>
        <translation>Burnout altitude of stage %1</translation>
    </message>
    <message>
        <source>Altitude during the powered flight</source>
        <translation>Altitude during the powered flight</translation>
    </message>
    <message>
        <source>At this height gravity is well below g&lt;sub&gt;0&lt;/sub&gt;; inverse-square gravity gives a more realistic apogee.</source>
        <translation>At this height gravity is well below g&lt;sub&gt;0&lt;/sub&gt;; inverse-square gravity gives a more realistic apogee.</translation>
    </message>
    <message>
        <source>Coasting to the apogee</source>
        <translation>Coasting to the apogee</translation>
    </message>
    <message>
        <source>Textbook check</source>
        <translation>Textbook check</translation>
    </message>
    <message>
        <source>Every value the book prints, against the value computed here. A printed value agrees when it is within one unit of its last digit.</source>
        <translation>Every value the book prints, against the value computed here. A printed value agrees when it is within one unit of its last digit.</translation>
    </message>
    <message>
        <source>step</source>
        <translation>step</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation>quantity</translation>
    </message>
    <message>
        <source>symbol</source>
        <translation>symbol</translation>
    </message>
    <message>
        <source>equation</source>
        <translation>equation</translation>
    </message>
    <message>
        <source>printed</source>
        <translation>printed</translation>
    </message>
    <message>
        <source>computed</source>
        <translation>computed</translation>
    </message>
    <message>
        <source>agrees</source>
        <translation>agrees</translation>
    </message>
    <message>
        <source>✓ yes</source>
        <translation>✓ yes</translation>
    </message>
    <message>
        <source>✗ no</source>
        <translation>✗ no</translation>
    </message>
    <message>
        <source>Not printed in the book, computed here</source>
        <translation>Not printed in the book, computed here</translation>
    </message>
    <message>
        <source>Worked solution</source>
        <translation>Worked solution</translation>
    </message>
    <message>
        <source>Stale.</source>
        <translation>Stale.</translation>
    </message>
    <message>
        <source>The input has errors; below is the solution of the last valid input.</source>
        <translation>The input has errors; below is the solution of the last valid input.</translation>
    </message>
    <message>
        <source>The input has errors; there is nothing to solve yet.</source>
        <translation>The input has errors; there is nothing to solve yet.</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Warnings</translation>
    </message>
    <message>
        <source>Cannot write %1 as PDF.</source>
        <translation>Cannot write %1 as PDF.</translation>
    </message>
    <message>
        <source>Velocity during the burn, 0 ≤ t ≤ t&lt;sub&gt;f&lt;/sub&gt;</source>
        <translation>Velocity during the burn, 0 ≤ t ≤ t&lt;sub&gt;f&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Altitude during the burn, 0 ≤ t ≤ t&lt;sub&gt;f&lt;/sub&gt;</source>
        <translation>Altitude during the burn, 0 ≤ t ≤ t&lt;sub&gt;f&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Velocity while coasting, t &amp;gt; t&lt;sub&gt;f&lt;/sub&gt;</source>
        <translation>Velocity while coasting, t &amp;gt; t&lt;sub&gt;f&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Altitude while coasting, t &amp;gt; t&lt;sub&gt;f&lt;/sub&gt;</source>
        <translation>Altitude while coasting, t &amp;gt; t&lt;sub&gt;f&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Launch and burnout mass of each sub-rocket, its mass ratio, payload ratio and structural ratio</source>
        <translation>Launch and burnout mass of each sub-rocket, its mass ratio, payload ratio and structural ratio</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 at %2</translation>
    </message>
    <message>
        <source>The steps below are the book's closed form: a vertical flight in constant gravity g&lt;sub&gt;0&lt;/sub&gt;, without air. This scenario has more (%1), which only the numerical trajectory (4.55, 4.56) takes into account; it gives %2. The report, the status bar and the charts of the flight show those.</source>
        <translation>The steps below are the book's closed form: a vertical flight in constant gravity g&lt;sub&gt;0&lt;/sub&gt;, without air. This scenario has more (%1), which only the numerical trajectory (4.55, 4.56) takes into account; it gives %2. The report, the status bar and the charts of the flight show those.</translation>
    </message>
    <message>
        <source>1. The same rocket as a single stage</source>
        <translation>1. The same rocket as a single stage</translation>
    </message>
    <message>
        <source>Mass ratio from the payload fraction</source>
        <translation>Mass ratio from the payload fraction</translation>
    </message>
    <message>
        <source>Final velocity in terms of ε and the payload fraction</source>
        <translation>Final velocity in terms of ε and the payload fraction</translation>
    </message>
    <message>
        <source>Final velocity of the single stage</source>
        <translation>Final velocity of the single stage</translation>
    </message>
    <message>
        <source>Launch mass</source>
        <translation>Launch mass</translation>
    </message>
    <message>
        <source>Empty mass and empty fraction</source>
        <translation>Empty mass and empty fraction</translation>
    </message>
    <message>
        <source>Propellant mass and propellant fraction</source>
        <translation>Propellant mass and propellant fraction</translation>
    </message>
    <message>
        <source>Existence equation, a check of the masses</source>
        <translation>Existence equation, a check of the masses</translation>
    </message>
    <message>
        <source>The masses of the rocket add up.</source>
        <translation>The masses of the rocket add up.</translation>
    </message>
    <message>
        <source>The masses of the rocket do not add up.</source>
        <translation>The masses of the rocket do not add up.</translation>
    </message>
    <message numerus="yes">
        <source>2. The same masses in %n stages</source>
        <translation>
            <numerusform>2. The same masses in %n stages</numerusform>
            <numerusform>2. The same masses in %n stages</numerusform>
        </translation>
    </message>
    <message>
        <source>the scenario chooses %1; then %2</source>
        <translation>the scenario chooses %1; then %2</translation>
    </message>
    <message>
        <source>Split of the stage mass</source>
        <translation>Split of the stage mass</translation>
    </message>
    <message>
        <source>Launch mass of each sub-rocket</source>
        <translation>Launch mass of each sub-rocket</translation>
    </message>
    <message>
        <source>Empty mass of each stage</source>
        <translation>Empty mass of each stage</translation>
    </message>
    <message>
        <source>Propellant mass of each stage</source>
        <translation>Propellant mass of each stage</translation>
    </message>
    <message>
        <source>Mass ratio and payload ratio of each sub-rocket</source>
        <translation>Mass ratio and payload ratio of each sub-rocket</translation>
    </message>
    <message numerus="yes">
        <source>Final velocity of the %n stages together</source>
        <translation>
            <numerusform>Final velocity of the %n stages together</numerusform>
            <numerusform>Final velocity of the %n stages together</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>One stage against %n stages</source>
        <translation>
            <numerusform>One stage against %n stages</numerusform>
            <numerusform>One stage against %n stages</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The same masses in %n stages reach %1 % more.</source>
        <translation>
            <numerusform>The same masses in %n stages reach %1 % more.</numerusform>
            <numerusform>The same masses in %n stages reach %1 % more.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The same masses in %n stages reach %1 % less.</source>
        <translation>
            <numerusform>The same masses in %n stages reach %1 % less.</numerusform>
            <numerusform>The same masses in %n stages reach %1 % less.</numerusform>
        </translation>
    </message>
    <message>
        <source>the split of the same stage mass that maximises %1 (Lagrange multipliers):</source>
        <translation>the split of the same stage mass that maximises %1 (Lagrange multipliers):</translation>
    </message>
    <message>
        <source>Ideal velocity in terms of ε and the payload fraction</source>
        <translation>Ideal velocity in terms of ε and the payload fraction</translation>
    </message>
    <message>
        <source>Ideal velocity of the single stage</source>
        <translation>Ideal velocity of the single stage</translation>
    </message>
    <message numerus="yes">
        <source>Ideal velocity of the %n stages together</source>
        <translation>
            <numerusform>Ideal velocity of the %n stages together</numerusform>
            <numerusform>Ideal velocity of the %n stages together</numerusform>
        </translation>
    </message>
    <message>
        <source>Orbit at burnout (beyond the chapter)</source>
        <translation>Orbit at burnout (beyond the chapter)</translation>
    </message>
    <message>
        <source>Gravitational parameter</source>
        <translation>Gravitational parameter</translation>
    </message>
    <message>
        <source>Velocity in space: the Earth's rotation added</source>
        <translation>Velocity in space: the Earth's rotation added</translation>
    </message>
    <message>
        <source>Circular velocity at the burnout altitude</source>
        <translation>Circular velocity at the burnout altitude</translation>
    </message>
    <message>
        <source>Specific energy and angular momentum</source>
        <translation>Specific energy and angular momentum</translation>
    </message>
    <message>
        <source>Eccentricity and perigee</source>
        <translation>Eccentricity and perigee</translation>
    </message>
    <message>
        <source>Semi-major axis, apogee and period</source>
        <translation>Semi-major axis, apogee and period</translation>
    </message>
    <message>
        <source>E ≥ 0: the vehicle escapes the Earth.</source>
        <translation>E ≥ 0: the vehicle escapes the Earth.</translation>
    </message>
    <message>
        <source>The perigee is above %1 km: the vehicle reaches orbit.</source>
        <translation>The perigee is above %1 km: the vehicle reaches orbit.</translation>
    </message>
    <message>
        <source>The perigee is below %1 km: the vehicle does not reach orbit; it has %2 % of the circular velocity.</source>
        <translation>The perigee is below %1 km: the vehicle does not reach orbit; it has %2 % of the circular velocity.</translation>
    </message>
    <message>
        <source>From the numerical flight's final burnout, the vehicle would coast on a Kepler orbit about the Earth's centre in the inverse-square gravity of (4.57). Below, GM is the Earth's gravitational parameter (μ is the mass ratio), E the specific energy (not the structural ratio ε) and H the angular momentum per unit mass.</source>
        <translation>From the numerical flight's final burnout, the vehicle would coast on a Kepler orbit about the Earth's centre in the inverse-square gravity of (4.57). Below, GM is the Earth's gravitational parameter (μ is the mass ratio), E the specific energy (not the structural ratio ε) and H the angular momentum per unit mass.</translation>
    </message>
    <message>
        <source>The numerical flight is computed over an Earth that does not turn, and it comes down at t = %1: the Earth's rotation, added only here, is what keeps the vehicle in orbit.</source>
        <translation>The numerical flight is computed over an Earth that does not turn, and it comes down at t = %1: the Earth's rotation, added only here, is what keeps the vehicle in orbit.</translation>
    </message>
    <message>
        <source>Coast before the ignition of stage %1</source>
        <translation>Coast before the ignition of stage %1</translation>
    </message>
    <message>
        <source>Altitude at the ignition of stage %1</source>
        <translation>Altitude at the ignition of stage %1</translation>
    </message>
    <message>
        <source>Stage %1 burns out at t = %2; the rest of the vehicle coasts %3 = %4 before stage %5 ignites, at %6 = %2 + %4 = &lt;b&gt;%7&lt;/b&gt;:</source>
        <translation>Stage %1 burns out at t = %2; the rest of the vehicle coasts %3 = %4 before stage %5 ignites, at %6 = %2 + %4 = &lt;b&gt;%7&lt;/b&gt;:</translation>
    </message>
    <message>
        <source>stage %1 after %2</source>
        <translation>stage %1 after %2</translation>
    </message>
    <message>
        <source>Coasts before ignition: %1.</source>
        <translation>Coasts before ignition: %1.</translation>
    </message>
    <message>
        <source>Stages whose I_sp and F are vacuum figures (I_sp,vac, F_vac): %1. The closed form, without air, uses them as they are; in the air the numerical flight takes p_a S_e off the thrust.</source>
        <translation>Stages whose I_sp and F are vacuum figures (I_sp,vac, F_vac): %1. The closed form, without air, uses them as they are; in the air the numerical flight takes p_a S_e off the thrust.</translation>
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
        <translation>C_L/C_D = %1 at C_L = %2</translation>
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
        <translation>Analytic polar C_D = C_D0 + k C_L² (4.35) with C_D0 = %1, k = %2, and C_L/C_D (4.36)</translation>
    </message>
    <message>
        <source> — C_D0 and k must be numbers greater than zero</source>
        <translation> — C_D0 and k must be numbers greater than zero</translation>
    </message>
    <message>
        <source>drag coefficient C_D</source>
        <translation>drag coefficient C_D</translation>
    </message>
    <message>
        <source>lift coefficient C_L</source>
        <translation>lift coefficient C_L</translation>
    </message>
    <message>
        <source>lift-to-drag ratio C_L/C_D</source>
        <translation>lift-to-drag ratio C_L/C_D</translation>
    </message>
    <message>
        <source>polar C_D(C_L) (4.35)</source>
        <translation>polar C_D(C_L) (4.35)</translation>
    </message>
    <message>
        <source>C_L/C_D (4.36)</source>
        <translation>C_L/C_D (4.36)</translation>
    </message>
    <message>
        <source>tangent from the origin, slope (C_L/C_D)max</source>
        <translation>tangent from the origin, slope (C_L/C_D)max</translation>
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
        <translation>zero-lift drag C_D0</translation>
    </message>
    <message>
        <source>Zero-lift drag C_&amp;D0</source>
        <translation>Zero-lift drag C_&amp;D0</translation>
    </message>
    <message>
        <source>Induced-drag factor &amp;k</source>
        <translation>Induced-drag factor &amp;k</translation>
    </message>
    <message>
        <source>Zero-lift drag coefficient C_D0</source>
        <translation>Zero-lift drag coefficient C_D0</translation>
    </message>
    <message>
        <source>Induced-drag factor k</source>
        <translation>Induced-drag factor k</translation>
    </message>
    <message>
        <source>Induced-drag factor k of the analytic polar C_D = C_D0 + k C_L², greater than 0, (4.35, 4.39)</source>
        <translation>Induced-drag factor k of the analytic polar C_D = C_D0 + k C_L², greater than 0, (4.35, 4.39)</translation>
    </message>
    <message>
        <source> — the polar of stage %1</source>
        <translation> — the polar of stage %1</translation>
    </message>
    <message>
        <source>Zero-lift drag coefficient C_D0 of the analytic polar, greater than 0, (4.35); taken from the lowest stage with induced_drag_factor or optimal_lift_coefficient, and typed here to explore</source>
        <translation>Zero-lift drag coefficient C_D0 of the analytic polar, greater than 0, (4.35); taken from the lowest stage with induced_drag_factor or optimal_lift_coefficient, and typed here to explore</translation>
    </message>
    <message>
        <source>hypersonic polar C_D0 + k |C_L|^n, n = %1 (4.44)</source>
        <translation>hypersonic polar C_D0 + k |C_L|^n, n = %1 (4.44)</translation>
    </message>
    <message>
        <source>C_D hypersonic (4.44)</source>
        <translation>C_D hypersonic (4.44)</translation>
    </message>
    <message>
        <source>a demonstration: the scenario has no polar of its own</source>
        <translation>a demonstration: the scenario has no polar of its own</translation>
    </message>
</context>
<context>
    <name>ascent::ui::CompareView</name>
    <message>
        <source>Double-click to rename; the box shows or hides the run on the charts</source>
        <translation>Double-click to rename; the box shows or hides the run on the charts</translation>
    </message>
    <message>
        <source>current scenario</source>
        <translation>current scenario</translation>
    </message>
    <message>
        <source>numbers from</source>
        <translation>numbers from</translation>
    </message>
    <message>
        <source>error</source>
        <translation>error</translation>
    </message>
    <message>
        <source>does not apply to this run</source>
        <translation>does not apply to this run</translation>
    </message>
    <message>
        <source>in brackets: the difference to the current scenario</source>
        <translation>in brackets: the difference to the current scenario</translation>
    </message>
    <message>
        <source>CSV for a spreadsheet, numbers as this language writes them (*.csv)</source>
        <translation>CSV for a spreadsheet, numbers as this language writes them (*.csv)</translation>
    </message>
    <message>
        <source>Export the Comparison</source>
        <translation>Export the Comparison</translation>
    </message>
    <message>
        <source>CSV data for scripts (*.csv)</source>
        <translation>CSV data for scripts (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export failed</translation>
    </message>
    <message>
        <source>&amp;Make Current</source>
        <translation>&amp;Make Current</translation>
    </message>
    <message>
        <source>Makes the chosen run the scenario again (one undo step); it stays pinned</source>
        <translation>Makes the chosen run the scenario again (one undo step); it stays pinned</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>Re&amp;move</translation>
    </message>
    <message>
        <source>Remove A&amp;ll</source>
        <translation>Remove A&amp;ll</translation>
    </message>
    <message>
        <source>Export CS&amp;V…</source>
        <translation>Export CS&amp;V…</translation>
    </message>
    <message>
        <source>Pinned runs:</source>
        <translation>Pinned runs:</translation>
    </message>
    <message>
        <source>Pinned runs</source>
        <translation>Pinned runs</translation>
    </message>
    <message>
        <source>Comparison of the results</source>
        <translation>Comparison of the results</translation>
    </message>
    <message>
        <source>Pin the current scenario (Pin Run, %2) to keep it as a reference: change the scenario, and every chart draws the pinned runs beside it, dashed, and this table compares their results. Up to %1 runs; they are saved with the file.</source>
        <translation>Pin the current scenario (Pin Run, %2) to keep it as a reference: change the scenario, and every chart draws the pinned runs beside it, dashed, and this table compares their results. Up to %1 runs; they are saved with the file.</translation>
    </message>
    <message>
        <source>quantity; (run − current)</source>
        <translation>quantity; (run − current)</translation>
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
        <translation>q_max = %1 kPa at t = %2 s, h = %3 km</translation>
    </message>
    <message>
        <source>on the way down: q_max = %1 kPa at h = %2 km</source>
        <translation>on the way down: q_max = %1 kPa at h = %2 km</translation>
    </message>
    <message>
        <source>Dynamic pressure, Mach number and flight-path angle: %1</source>
        <translation>Dynamic pressure, Mach number and flight-path angle: %1</translation>
    </message>
    <message>
        <source>No atmosphere model and a vertical flight: no dynamic pressure, no Mach number, γ = 90°</source>
        <translation>No atmosphere model and a vertical flight: no dynamic pressure, no Mach number, γ = 90°</translation>
    </message>
    <message>
        <source>Flight-path angle γ(t) (4.56); without an atmosphere model there is no q and no Mach number</source>
        <translation>Flight-path angle γ(t) (4.56); without an atmosphere model there is no q and no Mach number</translation>
    </message>
    <message>
        <source>Dynamic pressure q = ½ ρ V² and Mach number M (4.30); vertical flight, γ = 90°</source>
        <translation>Dynamic pressure q = ½ ρ V² and Mach number M (4.30); vertical flight, γ = 90°</translation>
    </message>
    <message>
        <source>Dynamic pressure q = ½ ρ V², Mach number M (4.30) and flight-path angle γ (4.56)</source>
        <translation>Dynamic pressure q = ½ ρ V², Mach number M (4.30) and flight-path angle γ (4.56)</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>time t [s]</translation>
    </message>
    <message>
        <source>dynamic pressure q [kPa]</source>
        <translation>dynamic pressure q [kPa]</translation>
    </message>
    <message>
        <source>Mach number M</source>
        <translation>Mach number M</translation>
    </message>
    <message>
        <source>flight-path angle γ [°]</source>
        <translation>flight-path angle γ [°]</translation>
    </message>
    <message>
        <source>dynamic pressure q</source>
        <translation>dynamic pressure q</translation>
    </message>
    <message>
        <source>flight-path angle γ</source>
        <translation>flight-path angle γ</translation>
    </message>
    <message>
        <source>maximum dynamic pressure q_max</source>
        <translation>maximum dynamic pressure q_max</translation>
    </message>
    <message>
        <source>t = %1 s, L = %2 kN</source>
        <translation>t = %1 s, L = %2 kN</translation>
    </message>
    <message>
        <source>Dynamic pressure q = ½ ρ V², Mach number M (4.30), flight-path angle γ (4.56) and lift L (4.27) at α = %1°</source>
        <translation>Dynamic pressure q = ½ ρ V², Mach number M (4.30), flight-path angle γ (4.56) and lift L (4.27) at α = %1°</translation>
    </message>
    <message>
        <source>lift L [kN]</source>
        <translation>lift L [kN]</translation>
    </message>
    <message>
        <source>lift L (4.27)</source>
        <translation>lift L (4.27)</translation>
    </message>
    <message>
        <source>dynamic pressure q [MPa]</source>
        <translation>dynamic pressure q [MPa]</translation>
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
        <translation>closed form: V_f = %1 m/s</translation>
    </message>
    <message>
        <source>h_max = %1 km at t = %2 s</source>
        <translation>h_max = %1 km at t = %2 s</translation>
    </message>
    <message>
        <source>closed form: h_max = %1 km</source>
        <translation>closed form: h_max = %1 km</translation>
    </message>
    <message>
        <source>t [s], numerical</source>
        <translation>t [s], numerical</translation>
    </message>
    <message>
        <source>V [m/s], numerical</source>
        <translation>V [m/s], numerical</translation>
    </message>
    <message>
        <source>h [m], numerical</source>
        <translation>h [m], numerical</translation>
    </message>
    <message>
        <source>t [s], closed form</source>
        <translation>t [s], closed form</translation>
    </message>
    <message>
        <source>V [m/s], closed form</source>
        <translation>V [m/s], closed form</translation>
    </message>
    <message>
        <source>h [m], closed form</source>
        <translation>h [m], closed form</translation>
    </message>
    <message>
        <source>Velocity and altitude: %1</source>
        <translation>Velocity and altitude: %1</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t), closed form only: %1</source>
        <translation>Velocity V(t) and altitude h(t), closed form only: %1</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t): numerical (solid) and closed form (dashed)</source>
        <translation>Velocity V(t) and altitude h(t): numerical (solid) and closed form (dashed)</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>time t [s]</translation>
    </message>
    <message>
        <source>velocity V [m/s]</source>
        <translation>velocity V [m/s]</translation>
    </message>
    <message>
        <source>altitude h [km]</source>
        <translation>altitude h [km]</translation>
    </message>
    <message>
        <source>V, numerical</source>
        <translation>V, numerical</translation>
    </message>
    <message>
        <source>h, numerical</source>
        <translation>h, numerical</translation>
    </message>
    <message>
        <source>V, closed form</source>
        <translation>V, closed form</translation>
    </message>
    <message>
        <source>h, closed form</source>
        <translation>h, closed form</translation>
    </message>
    <message>
        <source>burnout</source>
        <translation>burnout</translation>
    </message>
    <message>
        <source>burnout, closed form</source>
        <translation>burnout, closed form</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>apogee h_max</translation>
    </message>
    <message>
        <source>apogee, closed form</source>
        <translation>apogee, closed form</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t): numerical (solid), closed form (light, dashed) and the runs drawn beside it (their colours, see the legend)</source>
        <translation>Velocity V(t) and altitude h(t): numerical (solid), closed form (light, dashed) and the runs drawn beside it (their colours, see the legend)</translation>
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
        <translation>burnout %1</translation>
    </message>
    <message>
        <source>burnout</source>
        <translation>burnout</translation>
    </message>
    <message>
        <source>apogee</source>
        <translation>apogee</translation>
    </message>
    <message>
        <source>pitch-over</source>
        <translation>pitch-over</translation>
    </message>
    <message>
        <source>not defined: no atmosphere model</source>
        <translation>not defined: no atmosphere model</translation>
    </message>
    <message>
        <source>not defined: at rest, no air model or no reference area S</source>
        <translation>not defined: at rest, no air model or no reference area S</translation>
    </message>
    <message>
        <source>incompressible, M &lt; 0.5</source>
        <translation>incompressible, M &lt; 0.5</translation>
    </message>
    <message>
        <source>subsonic, 0.5 ≤ M &lt; 0.8</source>
        <translation>subsonic, 0.5 ≤ M &lt; 0.8</translation>
    </message>
    <message>
        <source>transonic, 0.8 ≤ M &lt; 1.2</source>
        <translation>transonic, 0.8 ≤ M &lt; 1.2</translation>
    </message>
    <message>
        <source>supersonic, 1.2 ≤ M &lt; 5</source>
        <translation>supersonic, 1.2 ≤ M &lt; 5</translation>
    </message>
    <message>
        <source>hypersonic, M ≥ 5</source>
        <translation>hypersonic, M ≥ 5</translation>
    </message>
    <message>
        <source>continuum, Kn_δ ≤ 0.01</source>
        <translation>continuum, Kn_δ ≤ 0.01</translation>
    </message>
    <message>
        <source>slip flow, 0.01 &lt; Kn_δ ≤ 1</source>
        <translation>slip flow, 0.01 &lt; Kn_δ ≤ 1</translation>
    </message>
    <message>
        <source>free molecular flow, Kn_δ &gt; 1</source>
        <translation>free molecular flow, Kn_δ &gt; 1</translation>
    </message>
    <message>
        <source>Speed band and flow regime: %1</source>
        <translation>Speed band and flow regime: %1</translation>
    </message>
    <message>
        <source>Speed band and flow regime: they need the US 1976 atmosphere model</source>
        <translation>Speed band and flow regime: they need the US 1976 atmosphere model</translation>
    </message>
    <message>
        <source>Speed band by M (4.30) and flow regime by Kn_δ (4.34) along the flight</source>
        <translation>Speed band by M (4.30) and flow regime by Kn_δ (4.34) along the flight</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>time t [s]</translation>
    </message>
    <message>
        <source>flow regime</source>
        <translation>flow regime</translation>
    </message>
    <message>
        <source>speed band</source>
        <translation>speed band</translation>
    </message>
    <message>
        <source>not defined</source>
        <translation>not defined</translation>
    </message>
    <message>
        <source>speed band (0 incompressible, 1 subsonic, 2 transonic, 3 supersonic, 4 hypersonic)</source>
        <translation>speed band (0 incompressible, 1 subsonic, 2 transonic, 3 supersonic, 4 hypersonic)</translation>
    </message>
    <message>
        <source>flow regime (0 continuum, 1 slip, 2 molecular)</source>
        <translation>flow regime (0 continuum, 1 slip, 2 molecular)</translation>
    </message>
    <message>
        <source>events: %1</source>
        <translation>events: %1</translation>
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
        <translation>bar (1 ideal ΔV, 2 gravity ΔV_G, 3 drag ΔV_D, 4 steering ΔV_C, 5 burnout V_f)</translation>
    </message>
    <message>
        <source>numerical [m/s]</source>
        <translation>numerical [m/s]</translation>
    </message>
    <message>
        <source>closed form [m/s]</source>
        <translation>closed form [m/s]</translation>
    </message>
    <message>
        <source>Velocity losses of the closed form only; %1</source>
        <translation>Velocity losses of the closed form only; %1</translation>
    </message>
    <message>
        <source>Velocity losses: %1</source>
        <translation>Velocity losses: %1</translation>
    </message>
    <message>
        <source>Velocity losses: the flight ended before the final burnout</source>
        <translation>Velocity losses: the flight ended before the final burnout</translation>
    </message>
    <message>
        <source>Velocity losses: ideal ΔV − (ΔV_G + ΔV_D + ΔV_C) = V_f (4.70–4.72)</source>
        <translation>Velocity losses: ideal ΔV − (ΔV_G + ΔV_D + ΔV_C) = V_f (4.70–4.72)</translation>
    </message>
    <message>
        <source>burnout velocity V_f</source>
        <translation>burnout velocity V_f</translation>
    </message>
    <message>
        <source>steering loss ΔV_C</source>
        <translation>steering loss ΔV_C</translation>
    </message>
    <message>
        <source>drag loss ΔV_D</source>
        <translation>drag loss ΔV_D</translation>
    </message>
    <message>
        <source>gravity loss ΔV_G</source>
        <translation>gravity loss ΔV_G</translation>
    </message>
    <message>
        <source>ideal velocity ΔV</source>
        <translation>ideal velocity ΔV</translation>
    </message>
    <message>
        <source>velocity [m/s]</source>
        <translation>velocity [m/s]</translation>
    </message>
    <message>
        <source>numerical (4.55, 4.56)</source>
        <translation>numerical (4.55, 4.56)</translation>
    </message>
    <message>
        <source>closed form: vertical, no air (4.96–4.110)</source>
        <translation>closed form: vertical, no air (4.96–4.110)</translation>
    </message>
    <message>
        <source>; the numerical ideal ΔV includes %1 m/s of pressure thrust (4.25)</source>
        <translation>; the numerical ideal ΔV includes %1 m/s of pressure thrust (4.25)</translation>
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
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Open &amp;Recent</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Edit</translation>
    </message>
    <message>
        <source>E&amp;xamples</source>
        <translation>E&amp;xamples</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;New</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Open…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Save</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Save &amp;As…</translation>
    </message>
    <message>
        <source>&amp;Export Chart…</source>
        <translation>&amp;Export Chart…</translation>
    </message>
    <message>
        <source>Export A&amp;ll…</source>
        <translation>Export A&amp;ll…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Undo</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Redo</translation>
    </message>
    <message>
        <source>&amp;Reset Zoom</source>
        <translation>&amp;Reset Zoom</translation>
    </message>
    <message>
        <source>&amp;Equations of the Chapter</source>
        <translation>&amp;Equations of the Chapter</translation>
    </message>
    <message>
        <source>&amp;About Ascent</source>
        <translation>&amp;About Ascent</translation>
    </message>
    <message>
        <source>Worked solution</source>
        <translation>Worked solution</translation>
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
        <translation>input has an error</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Untitled</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Unsaved changes</translation>
    </message>
    <message>
        <source>The scenario has changed. Save the changes?</source>
        <translation>The scenario has changed. Save the changes?</translation>
    </message>
    <message>
        <source>Open Scenario</source>
        <translation>Open Scenario</translation>
    </message>
    <message>
        <source>Cannot open the scenario</source>
        <translation>Cannot open the scenario</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Opened %1</translation>
    </message>
    <message>
        <source>Cannot save the scenario</source>
        <translation>Cannot save the scenario</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <source>Save Scenario</source>
        <translation>Save Scenario</translation>
    </message>
    <message>
        <source>Export Size</source>
        <translation>Export Size</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Width in pixels</source>
        <translation>Width in pixels</translation>
    </message>
    <message>
        <source>Height in pixels</source>
        <translation>Height in pixels</translation>
    </message>
    <message>
        <source>&amp;Width:</source>
        <translation>&amp;Width:</translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation>&amp;Height:</translation>
    </message>
    <message>
        <source>Export Worked Solution</source>
        <translation>Export Worked Solution</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export failed</translation>
    </message>
    <message>
        <source>Export Chart</source>
        <translation>Export Chart</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exported %1</translation>
    </message>
    <message>
        <source>Export All into Folder</source>
        <translation>Export All into Folder</translation>
    </message>
    <message>
        <source>The input has an error; correct it first.</source>
        <translation>The input has an error; correct it first.</translation>
    </message>
    <message>
        <source>Exported every chart and the report into %1</source>
        <translation>Exported every chart and the report into %1</translation>
    </message>
    <message>
        <source>Equations of the chapter</source>
        <translation>Equations of the chapter</translation>
    </message>
    <message>
        <source>About Ascent</source>
        <translation>About Ascent</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Ascent %1&lt;/h3&gt;&lt;p&gt;A calculator and plotter for the dynamics of rocket flight: mass budget, Tsiolkovsky's equation, vertical ascent, staging.&lt;/p&gt;&lt;p&gt;It accompanies chapter 4 of the Czech university textbook on space-flight mechanics, "Active motion of space bodies. Dynamics of rocket motion", and uses its symbols and equation numbers.&lt;/p&gt;&lt;p&gt;License: GPL-3.0-or-later.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Ascent %1&lt;/h3&gt;&lt;p&gt;A calculator and plotter for the dynamics of rocket flight: mass budget, Tsiolkovsky's equation, vertical ascent, staging.&lt;/p&gt;&lt;p&gt;It accompanies chapter 4 of the Czech university textbook on space-flight mechanics, "Active motion of space bodies. Dynamics of rocket motion", and uses its symbols and equation numbers.&lt;/p&gt;&lt;p&gt;License: GPL-3.0-or-later.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Ascent scenarios (*.ascent.json *.json);;All files (*)</source>
        <translation>Ascent scenarios (*.ascent.json *.json);;All files (*)</translation>
    </message>
    <message>
        <source>Ascent scenarios (*.ascent.json);;JSON files (*.json)</source>
        <translation>Ascent scenarios (*.ascent.json);;JSON files (*.json)</translation>
    </message>
    <message>
        <source>Curves of &amp;Fig. 4-11…</source>
        <translation>Curves of &amp;Fig. 4-11…</translation>
    </message>
    <message>
        <source>Chart. Plus and minus zoom, the arrow keys pan, Home resets.</source>
        <translation>Chart. Plus and minus zoom, the arrow keys pan, Home resets.</translation>
    </message>
    <message>
        <source>Solution</source>
        <comment>tab</comment>
        <translation>Solution</translation>
    </message>
    <message>
        <source> (numerical flight)</source>
        <translation> (numerical flight)</translation>
    </message>
    <message>
        <source>&amp;Export Worked Solution…</source>
        <translation>&amp;Export Worked Solution…</translation>
    </message>
    <message>
        <source>&amp;Copy Worked Solution</source>
        <translation>&amp;Copy Worked Solution</translation>
    </message>
    <message>
        <source>&amp;Copy Chart</source>
        <translation>&amp;Copy Chart</translation>
    </message>
    <message>
        <source>Copied to the clipboard</source>
        <translation>Copied to the clipboard</translation>
    </message>
    <message>
        <source>&amp;Presentation</source>
        <translation>&amp;Presentation</translation>
    </message>
    <message>
        <source>Full screen with the charts alone, for a projector (F11; Esc leaves)</source>
        <translation>Full screen with the charts alone, for a projector (F11; Esc leaves)</translation>
    </message>
    <message>
        <source>Show the &amp;Editor</source>
        <translation>Show the &amp;Editor</translation>
    </message>
    <message>
        <source>Export &amp;Flight Data…</source>
        <translation>Export &amp;Flight Data…</translation>
    </message>
    <message>
        <source>Every sampled curve of the flight in one table, a row per sample (CSV or JSON)</source>
        <translation>Every sampled curve of the flight in one table, a row per sample (CSV or JSON)</translation>
    </message>
    <message>
        <source>CSV for a spreadsheet, numbers as this language writes them (*.csv)</source>
        <translation>CSV for a spreadsheet, numbers as this language writes them (*.csv)</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;CSV data for scripts (*.csv)</source>
        <translation>PNG image (*.png);;SVG drawing (*.svg);;CSV data for scripts (*.csv)</translation>
    </message>
    <message>
        <source>Export Flight Data</source>
        <translation>Export Flight Data</translation>
    </message>
    <message>
        <source>CSV data for scripts (*.csv);;JSON data (*.json)</source>
        <translation>CSV data for scripts (*.csv);;JSON data (*.json)</translation>
    </message>
    <message>
        <source>; escapes the Earth</source>
        <translation>; escapes the Earth</translation>
    </message>
    <message>
        <source>; reaches orbit: perigee %1 km, apogee of the orbit %2 km</source>
        <translation>; reaches orbit: perigee %1 km, apogee of the orbit %2 km</translation>
    </message>
    <message>
        <source>; does not reach orbit: its orbit runs into the Earth (%1 m/s in space, %2 of the circular velocity)</source>
        <translation>; does not reach orbit: its orbit runs into the Earth (%1 m/s in space, %2 of the circular velocity)</translation>
    </message>
    <message>
        <source>; does not reach orbit: its perigee, %1 km, is below %2 km</source>
        <translation>; does not reach orbit: its perigee, %1 km, is below %2 km</translation>
    </message>
    <message>
        <source>&amp;Pin Run</source>
        <translation>&amp;Pin Run</translation>
    </message>
    <message>
        <source>Keeps the current solution as a reference run that every chart draws beside the scenario (%1)</source>
        <translation>Keeps the current solution as a reference run that every chart draws beside the scenario (%1)</translation>
    </message>
    <message>
        <source>Tool Bar</source>
        <translation>Tool Bar</translation>
    </message>
    <message>
        <source>Compare</source>
        <comment>tab</comment>
        <translation>Compare</translation>
    </message>
    <message>
        <source>Pinned as “%1”: the charts draw it dashed beside the scenario; the Compare tab lists it</source>
        <translation>Pinned as “%1”: the charts draw it dashed beside the scenario; the Compare tab lists it</translation>
    </message>
    <message>
        <source>&amp;Export Comparison…</source>
        <translation>&amp;Export Comparison…</translation>
    </message>
    <message>
        <source>&amp;Copy Comparison</source>
        <translation>&amp;Copy Comparison</translation>
    </message>
    <message>
        <source>The pinned runs and the current scenario side by side, and sweeps of a number</source>
        <translation>The pinned runs and the current scenario side by side, and sweeps of a number</translation>
    </message>
    <message>
        <source>Pinned runs</source>
        <comment>tab</comment>
        <translation>Pinned runs</translation>
    </message>
    <message>
        <source>Sweep</source>
        <comment>tab</comment>
        <translation>Sweep</translation>
    </message>
    <message>
        <source>One number of the scenario varied over a range: the results against it, and every variant on the charts</source>
        <translation>One number of the scenario varied over a range: the results against it, and every variant on the charts</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Undo</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Redo</translation>
    </message>
    <message>
        <source>Fields that are not numbers</source>
        <translation>Fields that are not numbers</translation>
    </message>
    <message>
        <source>The file would keep the last number of these fields, not what they show:</source>
        <translation>The file would keep the last number of these fields, not what they show:</translation>
    </message>
    <message>
        <source>Save Anyway</source>
        <translation>Save Anyway</translation>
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
        <translation>Mass budget of the sub-rockets: m_0i = m_Ei + m_Pi + m_PLi (4.73, 4.88)</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — stale: the input has an error</translation>
    </message>
    <message>
        <source>empty mass m_E</source>
        <translation>empty mass m_E</translation>
    </message>
    <message>
        <source>propellant m_P</source>
        <translation>propellant m_P</translation>
    </message>
    <message>
        <source>payload m_PL (all above the stage)</source>
        <translation>payload m_PL (all above the stage)</translation>
    </message>
    <message>
        <source>mass [kg]</source>
        <translation>mass [kg]</translation>
    </message>
    <message>
        <source>sub-rocket</source>
        <translation>sub-rocket</translation>
    </message>
    <message>
        <source>stage %1</source>
        <translation>stage %1</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>stage</translation>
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
        <translation>burnout: h = %1 km, v = %2 m/s</translation>
    </message>
    <message>
        <source>perigee: h = %1 km</source>
        <translation>perigee: h = %1 km</translation>
    </message>
    <message>
        <source>apogee: h = %1 km</source>
        <translation>apogee: h = %1 km</translation>
    </message>
    <message>
        <source>curve</source>
        <translation>curve</translation>
    </message>
    <message>
        <source>Orbit of the burnout state</source>
        <translation>Orbit of the burnout state</translation>
    </message>
    <message>
        <source>Orbit: %1</source>
        <translation>Orbit: %1</translation>
    </message>
    <message>
        <source>Orbit: it needs inverse-square gravity, g = g_0 (R / r)²</source>
        <translation>Orbit: it needs inverse-square gravity, g = g_0 (R / r)²</translation>
    </message>
    <message>
        <source>Orbit: the flight ends before its final burnout</source>
        <translation>Orbit: the flight ends before its final burnout</translation>
    </message>
    <message>
        <source>Orbit of the burnout state, to scale: reached, %1 × %2 km, period %3 min</source>
        <translation>Orbit of the burnout state, to scale: reached, %1 × %2 km, period %3 min</translation>
    </message>
    <message>
        <source>Orbit of the burnout state, to scale: it escapes from the Earth</source>
        <translation>Orbit of the burnout state, to scale: it escapes from the Earth</translation>
    </message>
    <message>
        <source>Orbit of the burnout state, to scale: not reached, the perigee is below %1 km</source>
        <translation>Orbit of the burnout state, to scale: not reached, the perigee is below %1 km</translation>
    </message>
    <message>
        <source>x [km], from the Earth's centre</source>
        <translation>x [km], from the Earth's centre</translation>
    </message>
    <message>
        <source>y [km], up through the pad</source>
        <translation>y [km], up through the pad</translation>
    </message>
    <message>
        <source>Earth's surface, R = %1 km</source>
        <translation>Earth's surface, R = %1 km</translation>
    </message>
    <message>
        <source>edge of space, h = 100 km</source>
        <translation>edge of space, h = 100 km</translation>
    </message>
    <message>
        <source>flight, relative to the ground</source>
        <translation>flight, relative to the ground</translation>
    </message>
    <message>
        <source>orbit of the burnout state (inertial)</source>
        <translation>orbit of the burnout state (inertial)</translation>
    </message>
    <message>
        <source>burnout</source>
        <translation>burnout</translation>
    </message>
    <message>
        <source>perigee</source>
        <translation>perigee</translation>
    </message>
    <message>
        <source>apogee</source>
        <translation>apogee</translation>
    </message>
</context>
<context>
    <name>ascent::ui::PayloadRatioFamilyDialog</name>
    <message>
        <source>Curves of Fig. 4-11</source>
        <translation>Curves of Fig. 4-11</translation>
    </message>
    <message>
        <source>Structural ratios ε of the curves</source>
        <translation>Structural ratios ε of the curves</translation>
    </message>
    <message>
        <source>Structural ratio ε = m_E / (m_E + m_P) (4.82) of each curve, separated by semicolons or spaces; each strictly between 0 and 1</source>
        <translation>Structural ratio ε = m_E / (m_E + m_P) (4.82) of each curve, separated by semicolons or spaces; each strictly between 0 and 1</translation>
    </message>
    <message>
        <source>Largest payload ratio λ shown</source>
        <translation>Largest payload ratio λ shown</translation>
    </message>
    <message>
        <source>Payload ratio λ = m_PL / (m_E + m_P) (4.78) at the right end of the axis</source>
        <translation>Payload ratio λ = m_PL / (m_E + m_P) (4.78) at the right end of the axis</translation>
    </message>
    <message>
        <source>Structural ratios &amp;ε:</source>
        <translation>Structural ratios &amp;ε:</translation>
    </message>
    <message>
        <source>Largest payload ratio &amp;λ:</source>
        <translation>Largest payload ratio &amp;λ:</translation>
    </message>
    <message>
        <source>ε: '%1' is not a number strictly between 0 and 1</source>
        <translation>ε: '%1' is not a number strictly between 0 and 1</translation>
    </message>
    <message>
        <source>ε: give at least one structural ratio</source>
        <translation>ε: give at least one structural ratio</translation>
    </message>
    <message>
        <source>ε: at most 12 curves</source>
        <translation>ε: at most 12 curves</translation>
    </message>
    <message>
        <source>λ: must be a number from 0.01 to 100</source>
        <translation>λ: must be a number from 0.01 to 100</translation>
    </message>
</context>
<context>
    <name>ascent::ui::PayloadRatioMapChart</name>
    <message>
        <source>ε = %1 (stage %2)</source>
        <translation>ε = %1 (stage %2)</translation>
    </message>
    <message>
        <source>stage %1: </source>
        <translation>stage %1: </translation>
    </message>
    <message>
        <source>Ideal velocity per specific impulse V_f / I_sp = ln((1 + λ) / (ε + λ)), (4.87)</source>
        <translation>Ideal velocity per specific impulse V_f / I_sp = ln((1 + λ) / (ε + λ)), (4.87)</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — stale: the input has an error</translation>
    </message>
    <message>
        <source>payload ratio λ = m_PL / (m_E + m_P) [1]</source>
        <translation>payload ratio λ = m_PL / (m_E + m_P) [1]</translation>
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
        <translation>design point</translation>
    </message>
    <message>
        <source>Fig. 4-11 of the book</source>
        <translation>Fig. 4-11 of the book</translation>
    </message>
    <message>
        <source>%1λ = %2, ε = %3, ΔV = %4 m/s</source>
        <translation>%1λ = %2, ε = %3, ΔV = %4 m/s</translation>
    </message>
    <message>
        <source>the book's point, λ = %1, ε = %2: ΔV = %3 m/s at I_sp = %4 m/s</source>
        <translation>the book's point, λ = %1, ε = %2: ΔV = %3 m/s at I_sp = %4 m/s</translation>
    </message>
    <message>
        <source>one stage of the same masses: λ = %1, ΔV = %2 m/s</source>
        <translation>one stage of the same masses: λ = %1, ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>one stage of the same masses</source>
        <translation>one stage of the same masses</translation>
    </message>
</context>
<context>
    <name>ascent::ui::ScenarioDocument</name>
    <message>
        <source>The scenario has no file yet; choose one with Save As.</source>
        <translation>The scenario has no file yet; choose one with Save As.</translation>
    </message>
    <message>
        <source>Run %1</source>
        <translation>Run %1</translation>
    </message>
    <message>
        <source>Only a solved scenario can be pinned: the input has an error.</source>
        <translation>Only a solved scenario can be pinned: the input has an error.</translation>
    </message>
    <message>
        <source>At most %1 runs can be pinned; remove one first.</source>
        <translation>At most %1 runs can be pinned; remove one first.</translation>
    </message>
    <message>
        <source>Make %1 the scenario</source>
        <translation>Make %1 the scenario</translation>
    </message>
</context>
<context>
    <name>ascent::ui::ScenarioEditor</name>
    <message>
        <source>Edit title</source>
        <translation>Edit title</translation>
    </message>
    <message>
        <source>optional</source>
        <translation>optional</translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation>Edit %1</translation>
    </message>
    <message>
        <source>payload ratio λ</source>
        <translation>payload ratio λ</translation>
    </message>
    <message>
        <source>Change how stage %1's mass is given</source>
        <translation>Change how stage %1's mass is given</translation>
    </message>
    <message>
        <source>Change how stage %1's propulsion is given</source>
        <translation>Change how stage %1's propulsion is given</translation>
    </message>
    <message>
        <source>Change gravity model</source>
        <translation>Change gravity model</translation>
    </message>
    <message>
        <source>Dimensionless mode</source>
        <translation>Dimensionless mode</translation>
    </message>
    <message>
        <source>Add stage</source>
        <translation>Add stage</translation>
    </message>
    <message>
        <source>Remove stage %1</source>
        <translation>Remove stage %1</translation>
    </message>
    <message>
        <source>Move stage %1 down the stack</source>
        <translation>Move stage %1 down the stack</translation>
    </message>
    <message>
        <source>Move stage %1 up the stack</source>
        <translation>Move stage %1 up the stack</translation>
    </message>
    <message>
        <source>The input has errors: these numbers belong to the last valid input.</source>
        <translation>The input has errors: these numbers belong to the last valid input.</translation>
    </message>
    <message>
        <source>The input has errors: nothing to show yet.</source>
        <translation>The input has errors: nothing to show yet.</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Vehicle</translation>
    </message>
    <message>
        <source>Stage %1</source>
        <translation>Stage %1</translation>
    </message>
    <message>
        <source>Messages about the input</source>
        <translation>Messages about the input</translation>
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
        <translation>&amp;Title</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Title</translation>
    </message>
    <message>
        <source>Title of the scenario, shown in reports</source>
        <translation>Title of the scenario, shown in reports</translation>
    </message>
    <message>
        <source>&amp;Payload mass m_PL (kg)</source>
        <translation>&amp;Payload mass m_PL (kg)</translation>
    </message>
    <message>
        <source>Payload mass m_PL in kilograms</source>
        <translation>Payload mass m_PL in kilograms</translation>
    </message>
    <message>
        <source>Payload mass m_PL in kg: what the last stage carries, (4.73)</source>
        <translation>Payload mass m_PL in kg: what the last stage carries, (4.73)</translation>
    </message>
    <message>
        <source>&amp;Launch mass m_0 (kg)</source>
        <translation>&amp;Launch mass m_0 (kg)</translation>
    </message>
    <message>
        <source>&amp;Gravity</source>
        <translation>&amp;Gravity</translation>
    </message>
    <message>
        <source>Gravity model</source>
        <translation>Gravity model</translation>
    </message>
    <message>
        <source>Gravity model: none (ideal velocity only, as in Example 4.3), constant g = g_0 (the book's vertical ascent, 4.96), or inverse square g = g_0 (r_z / (r_z + h))²</source>
        <translation>Gravity model: none (ideal velocity only, as in Example 4.3), constant g = g_0 (the book's vertical ascent, 4.96), or inverse square g = g_0 (r_z / (r_z + h))²</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>constant g_0</source>
        <translation>constant g_0</translation>
    </message>
    <message>
        <source>inverse square</source>
        <translation>inverse square</translation>
    </message>
    <message>
        <source>Standard gravity g_0 in metres per second squared</source>
        <translation>Standard gravity g_0 in metres per second squared</translation>
    </message>
    <message>
        <source>Standard gravity g_0 in m/s², 9.80665 m/s² at sea level, (4.96)</source>
        <translation>Standard gravity g_0 in m/s², 9.80665 m/s² at sea level, (4.96)</translation>
    </message>
    <message>
        <source>Earth &amp;radius r_z (m)</source>
        <translation>Earth &amp;radius r_z (m)</translation>
    </message>
    <message>
        <source>Earth radius r_z in metres</source>
        <translation>Earth radius r_z in metres</translation>
    </message>
    <message>
        <source>&amp;Dimensionless: λ, ε and I_sp only (Fig. 4-11)</source>
        <translation>&amp;Dimensionless: λ, ε and I_sp only (Fig. 4-11)</translation>
    </message>
    <message>
        <source>One stage given by its payload ratio λ, structural ratio ε and specific impulse I_sp, as in Fig. 4-11: V_f = I_sp ln((1 + λ) / (ε + λ)), (4.87)</source>
        <translation>One stage given by its payload ratio λ, structural ratio ε and specific impulse I_sp, as in Fig. 4-11: V_f = I_sp ln((1 + λ) / (ε + λ)), (4.87)</translation>
    </message>
    <message>
        <source>Dimensionless rocket</source>
        <translation>Dimensionless rocket</translation>
    </message>
    <message>
        <source>Payload ratio &amp;λ</source>
        <translation>Payload ratio &amp;λ</translation>
    </message>
    <message>
        <source>Payload ratio λ</source>
        <translation>Payload ratio λ</translation>
    </message>
    <message>
        <source>Payload ratio λ = m_PL / (m_E + m_P), (4.78)</source>
        <translation>Payload ratio λ = m_PL / (m_E + m_P), (4.78)</translation>
    </message>
    <message>
        <source>Structural ratio &amp;ε</source>
        <translation>Structural ratio &amp;ε</translation>
    </message>
    <message>
        <source>Structural ratio ε</source>
        <translation>Structural ratio ε</translation>
    </message>
    <message>
        <source>Specific impulse &amp;I_sp (m/s)</source>
        <translation>Specific impulse &amp;I_sp (m/s)</translation>
    </message>
    <message>
        <source>Specific impulse I_sp in metres per second</source>
        <translation>Specific impulse I_sp in metres per second</translation>
    </message>
    <message>
        <source>Stages, from the first (lowest) up</source>
        <translation>Stages, from the first (lowest) up</translation>
    </message>
    <message>
        <source>Mass given as</source>
        <translation>Mass given as</translation>
    </message>
    <message>
        <source>m_E or m_i (kg)</source>
        <translation>m_E or m_i (kg)</translation>
    </message>
    <message>
        <source>m_P (kg) or ε</source>
        <translation>m_P (kg) or ε</translation>
    </message>
    <message>
        <source>Propulsion</source>
        <translation>Propulsion</translation>
    </message>
    <message>
        <source>I_sp or F</source>
        <translation>I_sp or F</translation>
    </message>
    <message>
        <source>Stages</source>
        <translation>Stages</translation>
    </message>
    <message>
        <source>Stage %1: how the mass is given</source>
        <translation>Stage %1: how the mass is given</translation>
    </message>
    <message>
        <source>How the stage's mass is given: empty and propellant mass (m_E, m_P), stage mass and structural ratio (m_i, ε = m_E / m_i, 4.82), or stage mass and propellant mass</source>
        <translation>How the stage's mass is given: empty and propellant mass (m_E, m_P), stage mass and structural ratio (m_i, ε = m_E / m_i, 4.82), or stage mass and propellant mass</translation>
    </message>
    <message>
        <source>Stage %1: how the propulsion is given</source>
        <translation>Stage %1: how the propulsion is given</translation>
    </message>
    <message>
        <source>&amp;Add stage</source>
        <translation>&amp;Add stage</translation>
    </message>
    <message>
        <source>Adds a stage on top, a copy of the highest one</source>
        <translation>Adds a stage on top, a copy of the highest one</translation>
    </message>
    <message>
        <source>Re&amp;move stage</source>
        <translation>Re&amp;move stage</translation>
    </message>
    <message>
        <source>Remove stage</source>
        <translation>Remove stage</translation>
    </message>
    <message>
        <source>Removes the selected stage (the highest where none is selected)</source>
        <translation>Removes the selected stage (the highest where none is selected)</translation>
    </message>
    <message>
        <source>Move stage down the stack</source>
        <translation>Move stage down the stack</translation>
    </message>
    <message>
        <source>Move stage up the stack</source>
        <translation>Move stage up the stack</translation>
    </message>
    <message>
        <source>Derived from the input</source>
        <translation>Derived from the input</translation>
    </message>
    <message>
        <source>Numbers derived from the input</source>
        <translation>Numbers derived from the input</translation>
    </message>
    <message>
        <source>Computed by the model from the input; read-only</source>
        <translation>Computed by the model from the input; read-only</translation>
    </message>
    <message>
        <source>launch mass m_0 (kg), (4.73)</source>
        <translation>launch mass m_0 (kg), (4.73)</translation>
    </message>
    <message>
        <source>burnout mass m_f (kg)</source>
        <translation>burnout mass m_f (kg)</translation>
    </message>
    <message>
        <source>payload m_PL (kg), (4.88)</source>
        <translation>payload m_PL (kg), (4.88)</translation>
    </message>
    <message>
        <source>mass ratio μ = m_0 / m_f, (4.76)</source>
        <translation>mass ratio μ = m_0 / m_f, (4.76)</translation>
    </message>
    <message>
        <source>payload ratio λ, (4.78)</source>
        <translation>payload ratio λ, (4.78)</translation>
    </message>
    <message>
        <source>structural ratio ε, (4.82)</source>
        <translation>structural ratio ε, (4.82)</translation>
    </message>
    <message>
        <source>specific impulse I_sp (m/s)</source>
        <translation>specific impulse I_sp (m/s)</translation>
    </message>
    <message>
        <source>specific impulse I_sp (s)</source>
        <translation>specific impulse I_sp (s)</translation>
    </message>
    <message>
        <source>thrust F (N), (4.65)</source>
        <translation>thrust F (N), (4.65)</translation>
    </message>
    <message>
        <source>burn time t_f (s), (4.99)</source>
        <translation>burn time t_f (s), (4.99)</translation>
    </message>
    <message>
        <source>thrust-to-weight F / (m_0 g_0)</source>
        <translation>thrust-to-weight F / (m_0 g_0)</translation>
    </message>
    <message>
        <source>ideal velocity ΔV (m/s), (4.8, 4.13)</source>
        <translation>ideal velocity ΔV (m/s), (4.8, 4.13)</translation>
    </message>
    <message>
        <source>burnout velocity V_f (m/s)</source>
        <translation>burnout velocity V_f (m/s)</translation>
    </message>
    <message>
        <source>burnout altitude h_f (m)</source>
        <translation>burnout altitude h_f (m)</translation>
    </message>
    <message>
        <source>apogee h_max (m), (4.110)</source>
        <translation>apogee h_max (m), (4.110)</translation>
    </message>
    <message>
        <source>time of apogee t_max (s)</source>
        <translation>time of apogee t_max (s)</translation>
    </message>
    <message>
        <source>&amp;Standard gravity g_0 (m/s²)</source>
        <translation>&amp;Standard gravity g_0 (m/s²)</translation>
    </message>
    <message>
        <source>dimensionless empty mass m_E / m_0, (4.75)</source>
        <translation>dimensionless empty mass m_E / m_0, (4.75)</translation>
    </message>
    <message>
        <source>dimensionless propellant mass m_P / m_0</source>
        <translation>dimensionless propellant mass m_P / m_0</translation>
    </message>
    <message>
        <source>dimensionless payload m_PL / m_0</source>
        <translation>dimensionless payload m_PL / m_0</translation>
    </message>
    <message>
        <source>existence check: their sum is 1, (4.74)</source>
        <translation>existence check: their sum is 1, (4.74)</translation>
    </message>
    <message numerus="yes">
        <source>table (%n row(s))</source>
        <translation>
            <numerusform>table (%n row)</numerusform>
            <numerusform>table (%n rows)</numerusform>
        </translation>
    </message>
    <message>
        <source>This stage's C_D is a table over the Mach number from the scenario file; it is kept as it is and edited in the file.</source>
        <translation>This stage's C_D is a table over the Mach number from the scenario file; it is kept as it is and edited in the file.</translation>
    </message>
    <message>
        <source>Change atmosphere model</source>
        <translation>Change atmosphere model</translation>
    </message>
    <message>
        <source>Switch the gravity turn on</source>
        <translation>Switch the gravity turn on</translation>
    </message>
    <message>
        <source>Switch the gravity turn off</source>
        <translation>Switch the gravity turn off</translation>
    </message>
    <message>
        <source>Air, drag and gravity turn (numerical flight)</source>
        <translation>Air, drag and gravity turn (numerical flight)</translation>
    </message>
    <message>
        <source>A&amp;tmosphere</source>
        <translation>A&amp;tmosphere</translation>
    </message>
    <message>
        <source>Atmosphere model</source>
        <translation>Atmosphere model</translation>
    </message>
    <message>
        <source>none (vacuum)</source>
        <translation>none (vacuum)</translation>
    </message>
    <message>
        <source>US Standard Atmosphere 1976</source>
        <translation>US Standard Atmosphere 1976</translation>
    </message>
    <message>
        <source>Without an atmosphere model the drag coefficients, reference areas and nozzle exit areas below have no effect.</source>
        <translation>Without an atmosphere model the drag coefficients, reference areas and nozzle exit areas below have no effect.</translation>
    </message>
    <message>
        <source>Gravity &amp;turn (pitch-over)</source>
        <translation>Gravity &amp;turn (pitch-over)</translation>
    </message>
    <message>
        <source>Gravity turn</source>
        <translation>Gravity turn</translation>
    </message>
    <message>
        <source>Pitch-over time t (s)</source>
        <translation>Pitch-over time t (s)</translation>
    </message>
    <message>
        <source>Pitch-over time t in seconds</source>
        <translation>Pitch-over time t in seconds</translation>
    </message>
    <message>
        <source>Pitch-over time t in s since lift-off: the flight is vertical until then</source>
        <translation>Pitch-over time t in s since lift-off: the flight is vertical until then</translation>
    </message>
    <message>
        <source>Flight-path angle γ after the pitch-over in degrees</source>
        <translation>Flight-path angle γ after the pitch-over in degrees</translation>
    </message>
    <message>
        <source>Flight-path angle γ in degrees set at the pitch-over, above 0 and at most 90 (90: the flight stays vertical), (4.56)</source>
        <translation>Flight-path angle γ in degrees set at the pitch-over, above 0 and at most 90 (90: the flight stays vertical), (4.56)</translation>
    </message>
    <message>
        <source>Angle γ after the pitch-over (°)</source>
        <translation>Angle γ after the pitch-over (°)</translation>
    </message>
    <message>
        <source>Gravity turn: vertical until the pitch-over time, then the flight-path angle γ is set and follows (4.56), with the thrust along the body at the angle of attack α to the velocity (α_F = α). Off: a vertical flight.</source>
        <translation>Gravity turn: vertical until the pitch-over time, then the flight-path angle γ is set and follows (4.56), with the thrust along the body at the angle of attack α to the velocity (α_F = α). Off: a vertical flight.</translation>
    </message>
    <message>
        <source>Angle of attack α after the pitch-over in degrees, optional</source>
        <translation>Angle of attack α after the pitch-over in degrees, optional</translation>
    </message>
    <message>
        <source>Angle of attack α in degrees, from −90 to 90, held from the pitch-over on between the body axis (and the thrust, α_F = α) and the velocity: F cos α in (4.55), F sin α and the lift L in (4.56), F (1 − cos α) lost to steering. Empty or 0: the thrust along the velocity.</source>
        <translation>Angle of attack α in degrees, from −90 to 90, held from the pitch-over on between the body axis (and the thrust, α_F = α) and the velocity: F cos α in (4.55), F sin α and the lift L in (4.56), F (1 − cos α) lost to steering. Empty or 0: the thrust along the velocity.</translation>
    </message>
    <message>
        <source>0</source>
        <translation>0</translation>
    </message>
    <message>
        <source>Lift of each stage: the analytic polar (4.35–4.39), the lift-curve slope and the hypersonic forms (4.45, 4.46); they act with the atmosphere and an angle of attack:</source>
        <translation>Lift of each stage: the analytic polar (4.35–4.39), the lift-curve slope and the hypersonic forms (4.45, 4.46); they act with the atmosphere and an angle of attack:</translation>
    </message>
    <message>
        <source>Lift of the stages</source>
        <translation>Lift of the stages</translation>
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
        <translation>Angle of attack α (°)</translation>
    </message>
    <message>
        <source>apogee h_max (m), numerical flight (4.55, 4.56)</source>
        <translation>apogee h_max (m), numerical flight (4.55, 4.56)</translation>
    </message>
    <message>
        <source>Leave dimensionless mode</source>
        <translation>Leave dimensionless mode</translation>
    </message>
    <message>
        <source>Launch mass m_0 = m_E + m_P + m_PL in kg, (4.73). It defines the stage here: a single stage given by its structural ratio ε.</source>
        <translation>Launch mass m_0 = m_E + m_P + m_PL in kg, (4.73). It defines the stage here: a single stage given by its structural ratio ε.</translation>
    </message>
    <message>
        <source>Launch mass m_0 = m_PL + Σ m_i in kg, (4.74), from the stages and the payload. It can be typed only for a single stage given by its structural ratio ε; change the masses of the stages instead.</source>
        <translation>Launch mass m_0 = m_PL + Σ m_i in kg, (4.74), from the stages and the payload. It can be typed only for a single stage given by its structural ratio ε; change the masses of the stages instead.</translation>
    </message>
    <message>
        <source>Launch mass m_0 in kilograms</source>
        <translation>Launch mass m_0 in kilograms</translation>
    </message>
    <message>
        <source>Moves the selected stage one place lower, one row up in the table: it fires one stage earlier</source>
        <translation>Moves the selected stage one place lower, one row up in the table: it fires one stage earlier</translation>
    </message>
    <message>
        <source>Moves the selected stage one place higher, one row down in the table: it fires one stage later</source>
        <translation>Moves the selected stage one place higher, one row down in the table: it fires one stage later</translation>
    </message>
    <message>
        <source>Move do&amp;wn the stack</source>
        <translation>Move do&amp;wn the stack</translation>
    </message>
    <message>
        <source>Move &amp;up the stack</source>
        <translation>Move &amp;up the stack</translation>
    </message>
    <message>
        <source>Atmosphere model: none (vacuum, as the closed forms assume) or the US Standard Atmosphere 1976 up to 1000 km, whose density, pressure and speed of sound give the drag (4.28), the altitude thrust (4.23) and the Mach number (4.30)</source>
        <translation>Atmosphere model: none (vacuum, as the closed forms assume) or the US Standard Atmosphere 1976 up to 1000 km, whose density, pressure and speed of sound give the drag (4.28), the altitude thrust (4.23) and the Mach number (4.30)</translation>
    </message>
    <message>
        <source>Fly over a round Earth</source>
        <translation>Fly over a round Earth</translation>
    </message>
    <message>
        <source>Fly over a flat Earth</source>
        <translation>Fly over a flat Earth</translation>
    </message>
    <message>
        <source>Earth radius r_z in m, used by inverse-square gravity and the round Earth, (4.57)</source>
        <translation>Earth radius r_z in m, used by inverse-square gravity and the round Earth, (4.57)</translation>
    </message>
    <message>
        <source>Round &amp;Earth: curvature in (4.56)</source>
        <translation>Round &amp;Earth: curvature in (4.56)</translation>
    </message>
    <message>
        <source>Round Earth</source>
        <translation>Round Earth</translation>
    </message>
    <message>
        <source>Keeps the term V² cos γ / (r_z + h) in (4.56) and measures the downrange along the ground, so that a fast flight curves round the Earth; on by default with inverse-square gravity. It changes only a flight that is not vertical.</source>
        <translation>Keeps the term V² cos γ / (r_z + h) in (4.56) and measures the downrange along the ground, so that a fast flight curves round the Earth; on by default with inverse-square gravity. It changes only a flight that is not vertical.</translation>
    </message>
    <message>
        <source>Launch site's &amp;latitude φ (°)</source>
        <translation>Launch site's &amp;latitude φ (°)</translation>
    </message>
    <message>
        <source>Latitude of the launch site in degrees</source>
        <translation>Latitude of the launch site in degrees</translation>
    </message>
    <message>
        <source>Latitude φ of the launch site in degrees, from −90 to 90 (empty: the equator). The Earth's rotation adds ω_E (r_z + h) cos φ eastward to the velocity of the orbit at burnout; with inverse-square gravity.</source>
        <translation>Latitude φ of the launch site in degrees, from −90 to 90 (empty: the equator). The Earth's rotation adds ω_E (r_z + h) cos φ eastward to the velocity of the orbit at burnout; with inverse-square gravity.</translation>
    </message>
    <message>
        <source>Launch a&amp;zimuth A (°)</source>
        <translation>Launch a&amp;zimuth A (°)</translation>
    </message>
    <message>
        <source>Launch azimuth in degrees from north</source>
        <translation>Launch azimuth in degrees from north</translation>
    </message>
    <message>
        <source>Azimuth A of the flight in degrees from north, clockwise, from 0 to 360 (empty: 90, due east): how much of the Earth's rotation lies in the flight's plane (sin A) and across it (cos A).</source>
        <translation>Azimuth A of the flight in degrees from north, clockwise, from 0 to 360 (empty: 90, due east): how much of the Earth's rotation lies in the flight's plane (sin A) and across it (cos A).</translation>
    </message>
    <message>
        <source>How the stage's propulsion is given: specific impulse I_sp in m/s (= W_ef, 4.66), in seconds (I_sp / g_0), or thrust F, which needs the mass flow (I_sp = F / ṁ_P, 4.65). With a nozzle exit area these are the sea-level figures; the “vac” ones are the vacuum figures, F = F_vac − p_a S_e. A switch between the two keeps the engine: F_vac = F_0 + p_0 S_e.</source>
        <translation>How the stage's propulsion is given: specific impulse I_sp in m/s (= W_ef, 4.66), in seconds (I_sp / g_0), or thrust F, which needs the mass flow (I_sp = F / ṁ_P, 4.65). With a nozzle exit area these are the sea-level figures; the “vac” ones are the vacuum figures, F = F_vac − p_a S_e. A switch between the two keeps the engine: F_vac = F_0 + p_0 S_e.</translation>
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
        <translation>Duration of the pitch-over (s)</translation>
    </message>
    <message>
        <source>Duration of the pitch-over in seconds, optional</source>
        <translation>Duration of the pitch-over in seconds, optional</translation>
    </message>
    <message>
        <source>Duration of the pitch-over in s, optional: γ is steered from 90° to the angle above at a constant rate over this time, the thrust tilted by the angle of attack (4.56) needs, and F (1 − cos α) is lost to steering. Empty: γ is set at once.</source>
        <translation>Duration of the pitch-over in s, optional: γ is steered from 90° to the angle above at a constant rate over this time, the thrust tilted by the angle of attack (4.56) needs, and F (1 − cos α) is lost to steering. Empty: γ is set at once.</translation>
    </message>
    <message>
        <source>at once</source>
        <translation>at once</translation>
    </message>
    <message>
        <source>Drag and nozzle of each stage, and its coast before ignition; the drag of the stack is that of its lowest stage:</source>
        <translation>Drag and nozzle of each stage, and its coast before ignition; the drag of the stack is that of its lowest stage:</translation>
    </message>
    <message>
        <source>Drag, nozzle and coast of the stages</source>
        <translation>Drag, nozzle and coast of the stages</translation>
    </message>
    <message>
        <source>empty + propellant</source>
        <translation>empty + propellant</translation>
    </message>
    <message>
        <source>stage mass + ε</source>
        <translation>stage mass + ε</translation>
    </message>
    <message>
        <source>stage mass + propellant</source>
        <translation>stage mass + propellant</translation>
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
        <translation>Velocity and altitude</translation>
    </message>
    <message>
        <source>V_f / I_sp versus λ (Fig. 4-11)</source>
        <translation>V_f / I_sp versus λ (Fig. 4-11)</translation>
    </message>
    <message>
        <source>Staging</source>
        <translation>Staging</translation>
    </message>
    <message>
        <source>Mass budget</source>
        <translation>Mass budget</translation>
    </message>
    <message>
        <source>t = %1 s, %2 %3</source>
        <translation>t = %1 s, %2 %3</translation>
    </message>
    <message>
        <source>no flight to integrate: every stage needs its propellant mass flow ṁ_P</source>
        <translation>no flight to integrate: every stage needs its propellant mass flow ṁ_P</translation>
    </message>
    <message>
        <source>the numerical flight was not computed</source>
        <translation>the numerical flight was not computed</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — stale: the input has an error</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Trajectory</translation>
    </message>
    <message>
        <source>Flight history</source>
        <translation>Flight history</translation>
    </message>
    <message>
        <source>q, M and γ</source>
        <translation>q, M and γ</translation>
    </message>
    <message>
        <source>Losses</source>
        <translation>Losses</translation>
    </message>
    <message>
        <source>Flow regime</source>
        <translation>Flow regime</translation>
    </message>
    <message>
        <source>Aerodynamics</source>
        <translation>Aerodynamics</translation>
    </message>
    <message>
        <source>V(t), h(t)</source>
        <comment>tab</comment>
        <translation>V(t), h(t)</translation>
    </message>
    <message>
        <source>Fig. 4-11</source>
        <comment>tab</comment>
        <translation>Fig. 4-11</translation>
    </message>
    <message>
        <source>Staging</source>
        <comment>tab</comment>
        <translation>Staging</translation>
    </message>
    <message>
        <source>Masses</source>
        <comment>tab</comment>
        <translation>Masses</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <comment>tab</comment>
        <translation>Trajectory</translation>
    </message>
    <message>
        <source>q, M, γ</source>
        <comment>tab</comment>
        <translation>q, M, γ</translation>
    </message>
    <message>
        <source>Losses</source>
        <comment>tab</comment>
        <translation>Losses</translation>
    </message>
    <message>
        <source>Flow</source>
        <comment>tab</comment>
        <translation>Flow</translation>
    </message>
    <message>
        <source>Polar</source>
        <comment>tab</comment>
        <translation>Polar</translation>
    </message>
    <message>
        <source>m_2 = %1 kg: ΔV = %2 m/s</source>
        <translation>m_2 = %1 kg: ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>m_2 + … = %1 kg split optimally: ΔV = %2 m/s</source>
        <translation>m_2 + … = %1 kg split optimally: ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>Orbit around the Earth</source>
        <translation>Orbit around the Earth</translation>
    </message>
    <message>
        <source>Orbit</source>
        <comment>tab</comment>
        <translation>Orbit</translation>
    </message>
    <message>
        <source>History</source>
        <comment>tab</comment>
        <translation>History</translation>
    </message>
    <message>
        <source>Results against the swept value</source>
        <translation>Results against the swept value</translation>
    </message>
    <message>
        <source>Sweep</source>
        <comment>tab</comment>
        <translation>Sweep</translation>
    </message>
    <message>
        <source>Variants of %1:</source>
        <translation>Variants of %1:</translation>
    </message>
</context>
<context>
    <name>ascent::ui::StagingChart</name>
    <message>
        <source>Ideal velocity versus the split between the stages (same m_0, ε and I_sp)</source>
        <translation>Ideal velocity versus the split between the stages (same m_0, ε and I_sp)</translation>
    </message>
    <message>
        <source>Staging needs two or more stages</source>
        <translation>Staging needs two or more stages</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — stale: the input has an error</translation>
    </message>
    <message>
        <source>mass of the stages above the first [kg]</source>
        <translation>mass of the stages above the first [kg]</translation>
    </message>
    <message>
        <source>mass of the second stage m_2 [kg]</source>
        <translation>mass of the second stage m_2 [kg]</translation>
    </message>
    <message>
        <source>one stage of the same masses</source>
        <translation>one stage of the same masses</translation>
    </message>
    <message>
        <source>given split</source>
        <translation>given split</translation>
    </message>
    <message>
        <source>optimal split</source>
        <translation>optimal split</translation>
    </message>
    <message>
        <source>given: m_2 + … = %1 kg, ΔV = %2 m/s</source>
        <translation>given: m_2 + … = %1 kg, ΔV = %2 m/s</translation>
    </message>
    <message>
        <source>given: m_2 = %1 kg, ΔV = %2 m/s</source>
        <translation>given: m_2 = %1 kg, ΔV = %2 m/s</translation>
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
        <translation>one stage: ΔV = %1 m/s</translation>
    </message>
    <message>
        <source>ideal velocity ΔV (4.13) [m/s]</source>
        <translation>ideal velocity ΔV (4.13) [m/s]</translation>
    </message>
    <message>
        <source>ΔV, upper stages in the given proportions (4.13)</source>
        <translation>ΔV, upper stages in the given proportions (4.13)</translation>
    </message>
    <message>
        <source>ΔV of the split (4.13)</source>
        <translation>ΔV of the split (4.13)</translation>
    </message>
    <message>
        <source>ΔV, upper stages split optimally</source>
        <translation>ΔV, upper stages split optimally</translation>
    </message>
</context>
<context>
    <name>ascent::ui::SweepChart</name>
    <message>
        <source>at %1: %2 m/s</source>
        <translation>at %1: %2 m/s</translation>
    </message>
    <message>
        <source>at %1: %2 km</source>
        <translation>at %1: %2 km</translation>
    </message>
    <message>
        <source>at %1 no solution: %2</source>
        <translation>at %1 no solution: %2</translation>
    </message>
    <message>
        <source>Results against the swept value</source>
        <translation>Results against the swept value</translation>
    </message>
    <message>
        <source>Results against %1, %2 variants</source>
        <translation>Results against %1, %2 variants</translation>
    </message>
    <message>
        <source>swept value</source>
        <translation>swept value</translation>
    </message>
    <message>
        <source>value</source>
        <translation>value</translation>
    </message>
    <message>
        <source>velocity [m/s]</source>
        <translation>velocity [m/s]</translation>
    </message>
    <message>
        <source>altitude [km]</source>
        <translation>altitude [km]</translation>
    </message>
    <message>
        <source>ideal velocity ΔV (4.13)</source>
        <translation>ideal velocity ΔV (4.13)</translation>
    </message>
    <message>
        <source>burnout velocity V_f</source>
        <translation>burnout velocity V_f</translation>
    </message>
    <message>
        <source>gravity loss</source>
        <translation>gravity loss</translation>
    </message>
    <message>
        <source>drag loss</source>
        <translation>drag loss</translation>
    </message>
    <message>
        <source>burnout altitude h_f</source>
        <translation>burnout altitude h_f</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>apogee h_max</translation>
    </message>
    <message>
        <source>no solution (the tooltip says why)</source>
        <translation>no solution (the tooltip says why)</translation>
    </message>
    <message>
        <source>the scenario's value</source>
        <translation>the scenario's value</translation>
    </message>
</context>
<context>
    <name>ascent::ui::SweepView</name>
    <message>
        <source>The scenario has no number to sweep.</source>
        <translation>The scenario has no number to sweep.</translation>
    </message>
    <message>
        <source>“From” must be a number.</source>
        <translation>“From” must be a number.</translation>
    </message>
    <message>
        <source>“To” must be a number.</source>
        <translation>“To” must be a number.</translation>
    </message>
    <message>
        <source>“From” and “To” must differ.</source>
        <translation>“From” and “To” must differ.</translation>
    </message>
    <message>
        <source>Every variant has a solution.</source>
        <translation>Every variant has a solution.</translation>
    </message>
    <message>
        <source>%1 of %2 variants have no solution, the first at %3: %4</source>
        <translation>%1 of %2 variants have no solution, the first at %3: %4</translation>
    </message>
    <message>
        <source>&amp;Field:</source>
        <translation>&amp;Field:</translation>
    </message>
    <message>
        <source>F&amp;rom:</source>
        <translation>F&amp;rom:</translation>
    </message>
    <message>
        <source>&amp;To:</source>
        <translation>&amp;To:</translation>
    </message>
    <message>
        <source>&amp;Variants:</source>
        <translation>&amp;Variants:</translation>
    </message>
    <message>
        <source>&amp;Draw the variants on the charts</source>
        <translation>&amp;Draw the variants on the charts</translation>
    </message>
    <message>
        <source>Every variant with a solution on V(t), the trajectory and the other charts, coloured from the first value (dark) to the last (light)</source>
        <translation>Every variant with a solution on V(t), the trajectory and the other charts, coloured from the first value (dark) to the last (light)</translation>
    </message>
    <message>
        <source>The number of the scenario to vary; each edit of the scenario solves every variant again</source>
        <translation>The number of the scenario to vary; each edit of the scenario solves every variant again</translation>
    </message>
    <message>
        <source>The colour of each variant on the charts: from the first value to the last</source>
        <translation>The colour of each variant on the charts: from the first value to the last</translation>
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
        <translation>burnout %1: h = %2 km</translation>
    </message>
    <message>
        <source>burnout: h = %1 km</source>
        <translation>burnout: h = %1 km</translation>
    </message>
    <message>
        <source>pitch-over at t = %1 s</source>
        <translation>pitch-over at t = %1 s</translation>
    </message>
    <message>
        <source>h_max = %1 km at t = %2 s</source>
        <translation>h_max = %1 km at t = %2 s</translation>
    </message>
    <message>
        <source>h_max = %1 km at x = %2 km</source>
        <translation>h_max = %1 km at x = %2 km</translation>
    </message>
    <message>
        <source>impact at t = %1 s</source>
        <translation>impact at t = %1 s</translation>
    </message>
    <message>
        <source>impact at x = %1 km, t = %2 s</source>
        <translation>impact at x = %1 km, t = %2 s</translation>
    </message>
    <message>
        <source>closed form: h_max = %1 km</source>
        <translation>closed form: h_max = %1 km</translation>
    </message>
    <message>
        <source>Trajectory: %1</source>
        <translation>Trajectory: %1</translation>
    </message>
    <message>
        <source>Trajectory of the closed form: altitude h over time t (%1)</source>
        <translation>Trajectory of the closed form: altitude h over time t (%1)</translation>
    </message>
    <message>
        <source>Trajectory of a vertical flight, which has no downrange: altitude h over time t</source>
        <translation>Trajectory of a vertical flight, which has no downrange: altitude h over time t</translation>
    </message>
    <message>
        <source>Trajectory: altitude h over downrange x (4.49, 4.50)</source>
        <translation>Trajectory: altitude h over downrange x (4.49, 4.50)</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>time t [s]</translation>
    </message>
    <message>
        <source>downrange x [km]</source>
        <translation>downrange x [km]</translation>
    </message>
    <message>
        <source>altitude h [km]</source>
        <translation>altitude h [km]</translation>
    </message>
    <message>
        <source>numerical (4.55, 4.56)</source>
        <translation>numerical (4.55, 4.56)</translation>
    </message>
    <message>
        <source>closed form: vertical, no air (4.96–4.110)</source>
        <translation>closed form: vertical, no air (4.96–4.110)</translation>
    </message>
    <message>
        <source>closed form: vertical ascent, x = 0</source>
        <translation>closed form: vertical ascent, x = 0</translation>
    </message>
    <message>
        <source>edge of space, h = 100 km</source>
        <translation>edge of space, h = 100 km</translation>
    </message>
    <message>
        <source>burnout</source>
        <translation>burnout</translation>
    </message>
    <message>
        <source>pitch-over</source>
        <translation>pitch-over</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>apogee h_max</translation>
    </message>
    <message>
        <source>impact</source>
        <translation>impact</translation>
    </message>
    <message>
        <source>apogee, closed form</source>
        <translation>apogee, closed form</translation>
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
        <translation>h_max = %1 km at t = %2 s</translation>
    </message>
    <message>
        <source>stage (0 = coasting)</source>
        <translation>stage (0 = coasting)</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t), vertical ascent</source>
        <translation>Velocity V(t) and altitude h(t), vertical ascent</translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation> — stale: the input has an error</translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation>time t [s]</translation>
    </message>
    <message>
        <source>velocity V [m/s]</source>
        <translation>velocity V [m/s]</translation>
    </message>
    <message>
        <source>altitude h [km]</source>
        <translation>altitude h [km]</translation>
    </message>
    <message>
        <source>coasting</source>
        <translation>coasting</translation>
    </message>
    <message>
        <source>stage %1</source>
        <translation>stage %1</translation>
    </message>
    <message>
        <source>powered</source>
        <translation>powered</translation>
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
        <translation>burnout</translation>
    </message>
    <message>
        <source>burnout altitude</source>
        <translation>burnout altitude</translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation>apogee h_max</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t), closed form: vertical, no air, constant g_0 (the numerical flight is on the Trajectory tabs)</source>
        <translation>Velocity V(t) and altitude h(t), closed form: vertical, no air, constant g_0 (the numerical flight is on the Trajectory tabs)</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t) need the mass flow ṁ_P of every stage</source>
        <translation>Velocity V(t) and altitude h(t) need the mass flow ṁ_P of every stage</translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t) of a vertical ascent, closed form; the flight is a gravity turn (4.55, 4.56), see the Flight history tab</source>
        <translation>Velocity V(t) and altitude h(t) of a vertical ascent, closed form; the flight is a gravity turn (4.55, 4.56), see the Flight history tab</translation>
    </message>
    <message>
        <source>circular v_c = %1 m/s at the numerical h_f = %2 km</source>
        <translation>circular v_c = %1 m/s at the numerical h_f = %2 km</translation>
    </message>
</context>
</TS>