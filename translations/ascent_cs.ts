<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="cs_CZ">
<context>
    <name>ChartExport</name>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: exists and is not a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the folder cannot be created</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the folder is not writable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the image cannot be encoded</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <source>Ascent: a calculator and plotter for the dynamics of rocket flight (chapter 4 of the textbook). Without options it opens the window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the built-in textbook examples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the textbook example ID (4.1, 4.2, 4.3; &apos;all&apos; with --export-charts).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the scenario file FILE (JSON).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FILE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print the report as json or text, then exit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FORMAT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write every chart into DIR without a window, then exit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DIR</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Size of exported charts in pixels (default 1200x800).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WxH</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Format of exported charts: png, svg or csv (default png).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language of the window, reports and charts: cs or en.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LANG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Render the whole window offscreen into the PNG file FILE, then exit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A scenario file to open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>[file]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--language: must be cs or en, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only one scenario file can be given, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--example and a scenario file exclude each other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--scenario and a positional file exclude each other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--example: unknown example &apos;%1&apos;; the examples are 4.1, 4.2 and 4.3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--example all goes only with --export-charts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--size: must be WIDTHxHEIGHT in pixels, each from 16 to 10000, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--format: must be png, svg or csv, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--report: must be json or text, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--export-charts needs --example or --scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--report needs --example or --scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--size and --format go only with --export-charts or --screenshot</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Headless</name>
    <message>
        <source>%1: cannot be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Messages</name>
    <message>
        <source>payload mass m_PL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch mass m_0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>standard gravity g_0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Earth radius r_z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gravity model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>atmosphere model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>title</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>format version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples per curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pitch-over</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time t</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flight-path angle γ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty mass m_E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>propellant mass m_P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage mass m_i</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>structural ratio ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific impulse I_sp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific impulse I_sp in seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thrust F</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>propellant mass flow ṁ_P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drag coefficient C_D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference area S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nozzle exit area S_e</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of stage %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be greater than zero (got %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must not be negative (got %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be at most %1 (got %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must lie strictly between 0 and 1 (got %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be less than the stage mass %1 kg (got %2 kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be greater than the payload mass %1 kg (got %2 kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is needed when the stage is given by its thrust</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>does not lift off: thrust %1 N &lt; weight %2 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the vehicle needs at least one stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>at most %n stage(s) are supported</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>is missing: give a stage as empty and propellant mass, or as stage mass and structural ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>conflicts with the other mass keys: give either empty and propellant mass, or stage mass and structural ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is missing: give one of isp, isp_seconds or thrust</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>conflicts: give only one of isp, isp_seconds or thrust</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>goes only with a single stage given by its structural ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must increase from row to row (got %1 after %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2): %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QuickReference</name>
    <message>
        <source>Motion of a body of variable mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Meshchersky&apos;s equation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tsiolkovsky&apos;s equation, ideal velocity of one stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ideal velocity of n stages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thrust and impulse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thrust</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effective exhaust velocity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thrust with altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific impulse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burn time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Aerodynamics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aerodynamic forces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mach number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reynolds number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knudsen number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drag polar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lift coefficient of the best glide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>maximum lift-to-drag ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Equations of motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>along the flight path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>across the flight path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>velocity with drag and gravity losses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drag and gravity losses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass structure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>existence equation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>structural ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass ratio from λ and ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. 4-11</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload of a sub-rocket</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertical ascent, constant g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>velocity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout velocity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coasting flight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time of apogee</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>apogee (absolute ceiling)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>apogee by the energy method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Equations of chapter 4</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>Example 4.1: single-stage sounding rocket, vertical ascent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Example 4.2: two-stage sounding rocket, vertical ascent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Example 4.3: one stage versus two stages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>propellant mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burn time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout velocity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>apogee (absolute ceiling)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>apogee by the energy method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time of apogee</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific impulse of the stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burn time of the stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload of the sub-rocket</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch mass of the sub-rocket</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout velocity of the stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout altitude of the stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout velocity of the single stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dimensionless empty mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dimensionless propellant mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>existence equation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty mass of the stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>propellant mass of the stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass ratio of the stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload ratio of the stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ideal velocity of the two stages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gain of two stages over one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optimal mass of the second stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ideal velocity of the optimal split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Erratum: the book prints 80255 m, two digits transposed; the energy method gives exactly the 80225 m of (4.109).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Erratum: the book&apos;s h₂(t) leaves out V_f1·(t − t_f1), the height the second stage gains from the velocity it starts with, and misplaces a bracket in step m); 61465 m is what that flawed formula gives.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ascent report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gravity: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>constant, g0 = %1 m/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>inverse square</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch mass m_0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload mass m_PL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>final mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ideal velocity ΔV (4.13)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout time t_f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout velocity V_f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout altitude h_f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>apogee h_max, closed form (4.109)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>apogee h_max, energy method (4.110)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time of apogee t_max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gravity loss ΔV_G (4.72)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drag loss ΔV_D (4.71)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch mass of the sub-rocket m_0%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty mass m_E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>propellant mass m_P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload of the sub-rocket m_PL (4.88)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout mass m_f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass ratio μ (4.76)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload ratio λ (4.78)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>structural ratio ε (4.82)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific impulse I_sp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thrust F</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass flow ṁ_P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burn time t_f (4.99)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thrust-to-weight at ignition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ideal velocity (4.8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Staging</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the same masses as one stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optimal split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optimal mass of stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Textbook check (printed / computed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>agrees</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DISAGREES</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not printed in the book, computed here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ScenarioFile</name>
    <message>
        <source>null</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a boolean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an array</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nothing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a number, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a string, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: unknown key, ignored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be an object, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a pair [Mach, C_D]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must have at least one row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a whole number from 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is %1, newer than this version of Ascent reads (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be &quot;constant&quot;, &quot;none&quot; or &quot;inverse_square&quot;, not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be &quot;us1976&quot; or &quot;none&quot;, not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a whole number from 2 to 100000</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be an array, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file is larger than %1 KiB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file is not UTF-8 text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>line %1, column %2: invalid JSON: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file must hold one JSON object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: is a folder, not a scenario file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the file is larger than %2 KiB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be read: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be saved: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ascent::ui::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E&amp;xamples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export Chart…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export A&amp;ll…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset Zoom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Equations of the Chapter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About Ascent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Worked solution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ΔV = %1 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, h_max = %1 km</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>input has an error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The scenario has changed. Save the changes?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ascent scenarios (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ascent scenarios (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width in pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height in pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Width:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Worked Solution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Chart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;CSV data (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export All into Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The input has an error; correct it first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported every chart and the report into %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Equations of the chapter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About Ascent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Ascent %1&lt;/h3&gt;&lt;p&gt;A calculator and plotter for the dynamics of rocket flight: mass budget, Tsiolkovsky&apos;s equation, vertical ascent, staging.&lt;/p&gt;&lt;p&gt;It accompanies chapter 4 of the Czech university textbook on space-flight mechanics, &quot;Active motion of space bodies. Dynamics of rocket motion&quot;, and uses its symbols and equation numbers.&lt;/p&gt;&lt;p&gt;License: GPL-3.0-or-later.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ascent::ui::MassBudgetChart</name>
    <message>
        <source>%1: %2 kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass budget of the sub-rockets: m_0i = m_Ei + m_Pi + m_PLi (4.73, 4.88)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty mass m_E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>propellant m_P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload m_PL (all above the stage)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass [kg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sub-rocket</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ascent::ui::PayloadRatioMapChart</name>
    <message>
        <source>ε = %1 (stage %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage %1: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1λ = %2, ε = %3, V_f = %4 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ideal velocity per specific impulse V_f / I_sp = ln((1 + λ) / (ε + λ)), (4.87)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload ratio λ = m_PL / (m_E + m_P) [1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V_f / I_sp [1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ε = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>design point</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ascent::ui::ScenarioDocument</name>
    <message>
        <source>The scenario has no file yet; choose one with Save As.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ascent::ui::ScenarioEditor</name>
    <message>
        <source>Edit title</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optional</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload ratio λ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change how stage %1&apos;s mass is given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change how stage %1&apos;s propulsion is given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change gravity model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dimensionless mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move stage %1 down the stack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move stage %1 up the stack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The input has errors: these numbers belong to the last valid input.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The input has errors: nothing to show yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2): needs a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2): is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Messages about the input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_E (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_P (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_i (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I_sp (m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I_sp (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ṁ_P (kg/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empty mass m_E of the stage in kg: structure, tanks and engines, (4.73)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Propellant mass m_P of the stage in kg, (4.73)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stage mass m_i = m_E + m_P in kg, without what the stage carries, (4.88)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Structural ratio ε = m_E / (m_E + m_P), between 0 and 1, (4.82)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specific impulse I_sp = W_ef in m/s, the effective exhaust velocity, (4.66)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specific impulse I_sp in seconds: I_sp [s] = I_sp [m/s] / g_0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thrust F in N; with the mass flow it gives I_sp = F / ṁ_P, (4.65)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Propellant mass flow ṁ_P in kg/s; it gives the burn time t_f = m_P / ṁ_P, (4.99). Leave it empty for the ideal velocity only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty mass m_E in kilograms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>propellant mass m_P in kilograms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage mass m_i in kilograms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>structural ratio ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific impulse I_sp in metres per second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific impulse I_sp in seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thrust F in newtons</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>propellant mass flow ṁ_P in kilograms per second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stage %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Title</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Title</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Title of the scenario, shown in reports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Payload mass m_PL (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Payload mass m_PL in kilograms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Payload mass m_PL in kg: what the last stage carries, (4.73)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Launch mass m_0 (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Launch mass m_0 in kilograms, optional</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Launch mass m_0 = m_E + m_P + m_PL in kg, (4.73). Only for a single stage given by its structural ratio ε (as in Example 4.1); leave it empty otherwise.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Gravity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gravity model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gravity model: none (ideal velocity only, as in Example 4.3), constant g = g_0 (the book&apos;s vertical ascent, 4.96), or inverse square g = g_0 (r_z / (r_z + h))²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>constant g_0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>inverse square</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard gravity g_&amp;0 (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard gravity g_0 in metres per second squared</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard gravity g_0 in m/s², 9.80665 m/s² at sea level, (4.96)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Earth &amp;radius r_z (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Earth radius r_z in metres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Earth radius r_z in m, used by inverse-square gravity, (4.57)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Dimensionless: λ, ε and I_sp only (Fig. 4-11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One stage given by its payload ratio λ, structural ratio ε and specific impulse I_sp, as in Fig. 4-11: V_f = I_sp ln((1 + λ) / (ε + λ)), (4.87)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dimensionless rocket</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Payload ratio &amp;λ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Payload ratio λ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Payload ratio λ = m_PL / (m_E + m_P), (4.78)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Structural ratio &amp;ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Structural ratio ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specific impulse &amp;I_sp (m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specific impulse I_sp in metres per second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stages, from the first (lowest) up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass given as</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_E or m_i (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_P (kg) or ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Propulsion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I_sp or F</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_E and m_P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_i and ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_i and m_P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stage %1: how the mass is given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the stage&apos;s mass is given: empty and propellant mass (m_E, m_P), stage mass and structural ratio (m_i, ε = m_E / m_i, 4.82), or stage mass and propellant mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I_sp in m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I_sp in s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thrust F in N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stage %1: how the propulsion is given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the stage&apos;s propulsion is given: specific impulse I_sp in m/s (= W_ef, 4.66), in seconds (I_sp / g_0), or thrust F, which needs the mass flow (I_sp = F / ṁ_P, 4.65)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Add stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adds a stage on top, a copy of the highest one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;move stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Removes the selected stage (the highest where none is selected)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move &amp;down the stack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move stage down the stack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moves the selected stage one place lower: it fires one stage earlier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move u&amp;p the stack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move stage up the stack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moves the selected stage one place higher: it fires one stage later</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derived from the input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Numbers derived from the input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computed by the model from the input; read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch mass m_0 (kg), (4.73)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout mass m_f (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload m_PL (kg), (4.88)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass ratio μ = m_0 / m_f, (4.76)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>payload ratio λ, (4.78)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>structural ratio ε, (4.82)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m̂_E = m_E / m_0, (4.75)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m̂_P = m_P / m_0, (4.75)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m̂_PL = m_PL / m_0, (4.75)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>check m̂_E + m̂_P + m̂_PL = 1, (4.74)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific impulse I_sp (m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific impulse I_sp (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thrust F (N), (4.65)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burn time t_f (s), (4.99)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thrust-to-weight F / (m_0 g_0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ideal velocity ΔV (m/s), (4.8, 4.13)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout velocity V_f (m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout altitude h_f (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>apogee h_max (m), (4.110)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time of apogee t_max (s)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ascent::ui::SolutionChart</name>
    <message>
        <source>ε = %1, λ = %2: V_f / I_sp = %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity and altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V_f / I_sp versus λ (Fig. 4-11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Staging</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass budget</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_2 = %1 kg: V_f = %2 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t = %1 s, %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ascent::ui::StagingChart</name>
    <message>
        <source>given: m_2 = %1 kg, V_f = %2 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optimum: m_2 = %1 kg, V_f = %2 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>one stage: V_f = %1 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ideal velocity versus the split between the stages (same m_0, ε and I_sp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Staging needs two or more stages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the stages above the first [kg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the second stage m_2 [kg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ideal velocity V_f [m/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V_f of the split (4.13)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>one stage of the same masses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>given split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optimal split</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ascent::ui::VelocityAltitudeChart</name>
    <message>
        <source>t_f%1 = %2 s, V_f%1 = %3 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>h_f%1 = %2 km</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>h_max = %1 km at t = %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage (0 = coasting)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity V(t) and altitude h(t), vertical ascent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — stale: the input has an error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time t [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>velocity V [m/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>altitude h [km]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coasting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>powered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>h, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>burnout altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>apogee h_max</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ascent::ui::WorkedSolutionView</name>
    <message>
        <source>Given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no gravity (g = 0): the ideal velocity only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Solution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Propellant mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Burn time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Burnout velocity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ideal velocity (no losses)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Burnout mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Burnout altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity during the burn, 0 ≤ t ≤ t_f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Altitude during the burn, 0 ≤ t ≤ t_f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V [m/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>h [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Without gravity the rocket keeps its burnout velocity: there is no apogee.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity while coasting, t &gt; t_f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Altitude while coasting, t &gt; t_f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>check by the energy method (4.110):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apogee (absolute ceiling)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time of apogee</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Payload of each sub-rocket: everything above its stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Launch and burnout mass of each sub-rocket</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>check: μ&lt;sub&gt;i&lt;/sub&gt; = (1 + λ&lt;sub&gt;i&lt;/sub&gt;) / (ε&lt;sub&gt;i&lt;/sub&gt; + λ&lt;sub&gt;i&lt;/sub&gt;) (4.95)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass ratio, payload ratio and structural ratio of each sub-rocket</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the gravity loss is ΔV − V&lt;sub&gt;f&lt;/sub&gt; = %1 (4.72)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ideal velocity of the stages together (no gravity, no drag)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The same masses as a single stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the stages give %1 % more</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the split of the same stage mass that maximises ΔV (Lagrange multipliers):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimal split between the stages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empty and propellant mass of each stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specific impulse of each stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Burn time of each stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity during the burn of stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Burnout velocity of stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity during the powered flight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from the formulas above:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Altitude during the burn of stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The term %1 is the height the stage gains from the velocity it starts with.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Burnout altitude of stage %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Altitude during the powered flight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At this height gravity is well below g&lt;sub&gt;0&lt;/sub&gt;; inverse-square gravity gives a more realistic apogee.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coasting to the apogee</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Textbook check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every value the book prints, against the value computed here. A printed value agrees when it is within one unit of its last digit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>symbol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>equation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>printed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>computed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>agrees</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>✓ yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>✗ no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Erratum.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not printed in the book, computed here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Worked solution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stale.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The input has errors; below is the solution of the last valid input.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The input has errors; there is nothing to solve yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1 as PDF.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
