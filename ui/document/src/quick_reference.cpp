#include <ascent/document/quick_reference.hpp>

namespace ascent::ui {

QString QuickReference::html()
{
    struct Row {
        const char* number;
        const char* formula; // language-neutral HTML
        const char* meaning; // translated
    };
    struct Section {
        const char* title;
        std::initializer_list<Row> rows;
    };
    static const Section sections[] = {
        {QT_TR_NOOP("Motion of a body of variable mass"),
         {{"4.5", "m dV/dt = ΣF − W dm/dt", QT_TR_NOOP("Meshchersky's equation")},
          {"4.8", "V<sub>f</sub> = V<sub>0</sub> + W ln(m<sub>0</sub>/m<sub>f</sub>)",
           QT_TR_NOOP("Tsiolkovsky's equation, ideal velocity of one stage")},
          {"4.13", "V<sub>f</sub> = Σ W<sub>ef,i</sub> ln(m<sub>0</sub>/m<sub>f</sub>)<sub>i</sub>",
           QT_TR_NOOP("ideal velocity of n stages")}}},
        {QT_TR_NOOP("Thrust and impulse"),
         {{"4.18", "F = W ṁ<sub>P</sub> + (p<sub>e</sub> − p<sub>a</sub>) S<sub>e</sub>",
           QT_TR_NOOP("thrust")},
          {"4.20", "W<sub>ef</sub> = W + (p<sub>e</sub> − p<sub>a</sub>) S<sub>e</sub>/ṁ<sub>P</sub>",
           QT_TR_NOOP("effective exhaust velocity")},
          {"4.22–4.25", "F = F<sub>0</sub> + p<sub>0</sub> S<sub>e</sub> (1 − p<sub>a</sub>/p<sub>0</sub>)",
           QT_TR_NOOP("thrust with altitude")},
          {"4.65", "I<sub>sp</sub> = I/m<sub>P</sub> = F/ṁ<sub>P</sub> = W<sub>ef</sub>",
           QT_TR_NOOP("specific impulse")},
          {"4.69", "Δt = (I<sub>sp</sub>/F)(m<sub>0</sub> − m<sub>f</sub>)", QT_TR_NOOP("burn time")}}},
        {QT_TR_NOOP("Aerodynamics"),
         {{"4.26–4.28", "R, L, D = C ½ρV² S", QT_TR_NOOP("aerodynamic forces")},
          {"4.30", "M = V/a", QT_TR_NOOP("Mach number")},
          {"4.31", "Re = V l/ν", QT_TR_NOOP("Reynolds number")},
          {"4.33", "Kn = √(πκ/2) M/Re", QT_TR_NOOP("Knudsen number")},
          {"4.35", "C<sub>D</sub> = C<sub>D0</sub> + k C<sub>L</sub>²", QT_TR_NOOP("drag polar")},
          {"4.38", "C<sub>L</sub>* = √(C<sub>D0</sub>/k)", QT_TR_NOOP("lift coefficient of the best glide")},
          {"4.43", "(C<sub>L</sub>/C<sub>D</sub>)<sub>max</sub> = C<sub>L</sub>*/(2 C<sub>D0</sub>)",
           QT_TR_NOOP("maximum lift-to-drag ratio")}}},
        {QT_TR_NOOP("Equations of motion"),
         {{"4.55", "m dV/dt = F cos α<sub>F</sub> − D − m g sin γ", QT_TR_NOOP("along the flight path")},
          {"4.56", "−m V dγ/dt = −F sin α<sub>F</sub> − L + m g cos γ − m V² cos γ/(r<sub>z</sub> + h)",
           QT_TR_NOOP("across the flight path")},
          {"4.70", "V = I<sub>sp</sub> ln(m<sub>0</sub>/m) − ΔV<sub>D</sub> − ΔV<sub>G</sub>",
           QT_TR_NOOP("velocity with drag and gravity losses")},
          {"4.71, 4.72", "ΔV<sub>D</sub> = ∫ D/m dt, ΔV<sub>G</sub> = ∫ g sin γ dt",
           QT_TR_NOOP("drag and gravity losses")}}},
        {QT_TR_NOOP("Mass structure"),
         {{"4.73", "m<sub>0</sub> = m<sub>E</sub> + m<sub>P</sub> + m<sub>PL</sub>",
           QT_TR_NOOP("launch mass")},
          {"4.74", "m̂<sub>E</sub> + m̂<sub>P</sub> + m̂<sub>PL</sub> = 1", QT_TR_NOOP("existence equation")},
          {"4.76", "μ = m<sub>0</sub>/m<sub>f</sub>", QT_TR_NOOP("mass ratio")},
          {"4.78", "λ = m<sub>PL</sub>/(m<sub>E</sub> + m<sub>P</sub>)", QT_TR_NOOP("payload ratio")},
          {"4.82", "ε = m<sub>E</sub>/(m<sub>E</sub> + m<sub>P</sub>)", QT_TR_NOOP("structural ratio")},
          {"4.86", "μ = (1 + λ)/(ε + λ)", QT_TR_NOOP("mass ratio from λ and ε")},
          {"4.87", "V<sub>f</sub> = I<sub>sp</sub> ln((1 + λ)/(ε + λ))", QT_TR_NOOP("Fig. 4-11")},
          {"4.88", "m<sub>PL,i</sub> = m<sub>PL</sub> + Σ<sub>k&gt;i</sub> m<sub>k</sub>",
           QT_TR_NOOP("payload of a sub-rocket")}}},
        {QT_TR_NOOP("Vertical ascent, constant g"),
         {{"4.96", "V(t) = I<sub>sp</sub> ln(m<sub>0</sub>/m(t)) − g<sub>0</sub> t", QT_TR_NOOP("velocity")},
          {"4.99", "t<sub>f</sub> = m<sub>P</sub>/ṁ<sub>P</sub>", QT_TR_NOOP("burn time")},
          {"4.100",
           "V<sub>f</sub> = I<sub>sp</sub> ln μ − g<sub>0</sub> (m<sub>f</sub>/ṁ<sub>P</sub>)(μ − 1)",
           QT_TR_NOOP("burnout velocity")},
          {"4.103",
           "h(t) = (I<sub>sp</sub>/ṁ<sub>P</sub>)[m ln(m/m<sub>0</sub>) + m<sub>0</sub> − m] − ½ "
           "g<sub>0</sub> t²",
           QT_TR_NOOP("altitude")},
          {"4.104",
           "h<sub>f</sub> = I<sub>sp</sub> (m<sub>f</sub>/ṁ<sub>P</sub>)(μ − 1 − ln μ) − ½ g<sub>0</sub> "
           "(m<sub>f</sub>/ṁ<sub>P</sub>)² (μ − 1)²",
           QT_TR_NOOP("burnout altitude")},
          {"4.105, 4.106",
           "V = V<sub>f</sub> − g<sub>0</sub>(t − t<sub>f</sub>), h = h<sub>f</sub> + V<sub>f</sub>(t − "
           "t<sub>f</sub>) − ½ g<sub>0</sub>(t − t<sub>f</sub>)²",
           QT_TR_NOOP("coasting flight")},
          {"4.108", "t<sub>max</sub> = (I<sub>sp</sub>/g<sub>0</sub>) ln μ", QT_TR_NOOP("time of apogee")},
          {"4.109",
           "h<sub>max</sub> = I<sub>sp</sub> (m<sub>f</sub>/ṁ<sub>P</sub>)(μ − 1 − μ ln μ) + (I<sub>sp</sub> "
           "ln μ)²/(2 g<sub>0</sub>)",
           QT_TR_NOOP("apogee (absolute ceiling)")},
          {"4.110", "h<sub>max</sub> = V<sub>f</sub>²/(2 g<sub>0</sub>) + h<sub>f</sub>",
           QT_TR_NOOP("apogee by the energy method")}}},
    };
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Equations of chapter 4"));
    for (const Section& s : sections) {
        html += QStringLiteral("<h3>%1</h3><table cellpadding='4'>").arg(tr(s.title));
        for (const Row& r : s.rows)
            html += QStringLiteral("<tr><td>(%1)</td><td><i>%2</i></td><td>%3</td></tr>")
                        .arg(QString::fromUtf8(r.number), QString::fromUtf8(r.formula), tr(r.meaning));
        html += QStringLiteral("</table>");
    }
    return html;
}

} // namespace ascent::ui
