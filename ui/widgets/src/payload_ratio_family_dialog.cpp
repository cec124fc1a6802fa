#include <ascent/widgets/payload_ratio_family_dialog.hpp>

#include <ascent/document/number_format.hpp>

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>

#include <algorithm>

namespace ascent::ui {

PayloadRatioFamilyDialog::PayloadRatioFamilyDialog(const std::vector<double>& ratios, double maxLambda,
                                                   QWidget* parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Curves of Fig. 4-11"));
    auto* form = new QFormLayout(this);
    QStringList texts;
    for (double e : ratios)
        texts << formatSignificant(e, 6);
    m_ratiosEdit = new QLineEdit(texts.join(QStringLiteral("; ")));
    m_ratiosEdit->setAccessibleName(tr("Structural ratios ε of the curves"));
    m_ratiosEdit->setToolTip(tr("Structural ratio ε = m_E / (m_E + m_P) (4.82) of each curve, separated by "
                                "semicolons or spaces; each strictly between 0 and 1"));
    m_maxLambdaEdit = new QLineEdit(formatSignificant(maxLambda, 6));
    m_maxLambdaEdit->setAccessibleName(tr("Largest payload ratio λ shown"));
    m_maxLambdaEdit->setToolTip(
        tr("Payload ratio λ = m_PL / (m_E + m_P) (4.78) at the right end of the axis"));
    form->addRow(tr("Structural ratios &ε:"), m_ratiosEdit);
    form->addRow(tr("Largest payload ratio &λ:"), m_maxLambdaEdit);
    m_message = new QLabel;
    m_message->setWordWrap(true);
    form->addRow(m_message);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_ratiosEdit, &QLineEdit::textChanged, this, &PayloadRatioFamilyDialog::validate);
    connect(m_maxLambdaEdit, &QLineEdit::textChanged, this, &PayloadRatioFamilyDialog::validate);
    validate();
}

void PayloadRatioFamilyDialog::validate()
{
    QString problem;
    std::vector<double> ratios;
    static const QRegularExpression separators(QStringLiteral("[;\\s]+"));
    for (const QString& part : m_ratiosEdit->text().split(separators, Qt::SkipEmptyParts)) {
        double e = 0;
        if (!parseNumber(part, e) || !(e > 0.0 && e < 1.0)) {
            problem = tr("ε: '%1' is not a number strictly between 0 and 1").arg(part);
            break;
        }
        ratios.push_back(e);
    }
    if (problem.isEmpty() && ratios.empty())
        problem = tr("ε: give at least one structural ratio");
    if (problem.isEmpty() && ratios.size() > 12)
        problem = tr("ε: at most 12 curves");
    double lambda = 0;
    if (problem.isEmpty() &&
        (!parseNumber(m_maxLambdaEdit->text(), lambda) || !(lambda >= 0.01 && lambda <= 100.0)))
        problem = tr("λ: must be a number from 0.01 to 100");
    m_message->setText(problem);
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
    if (problem.isEmpty()) {
        std::sort(ratios.begin(), ratios.end());
        m_ratios = ratios;
        m_maxLambda = lambda;
    }
}

} // namespace ascent::ui
