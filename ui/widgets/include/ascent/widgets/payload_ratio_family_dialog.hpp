#pragma once
// Asks for the curves of the V_f / I_sp map (Fig. 4-11): the structural ratios ε of the family and the
// largest payload ratio λ shown.
#include <QDialog>

#include <vector>

class QDialogButtonBox;
class QLabel;
class QLineEdit;

namespace ascent::ui {

class PayloadRatioFamilyDialog : public QDialog {
    Q_OBJECT
public:
    PayloadRatioFamilyDialog(const std::vector<double>& structuralRatios, double maxPayloadRatio,
                             QWidget* parent = nullptr);
    /// The ε typed, each strictly between 0 and 1, sorted; valid only when accepted.
    std::vector<double> structuralRatios() const { return m_ratios; }
    double maxPayloadRatio() const { return m_maxLambda; }
    QLineEdit* ratiosEdit() const { return m_ratiosEdit; }
    QLineEdit* maxLambdaEdit() const { return m_maxLambdaEdit; }

private:
    void validate();

    QLineEdit* m_ratiosEdit;
    QLineEdit* m_maxLambdaEdit;
    QLabel* m_message;
    QDialogButtonBox* m_buttons;
    std::vector<double> m_ratios;
    double m_maxLambda = 0.5;
};

} // namespace ascent::ui
