#pragma once
// The form a person types the scenario into, bound to the ScenarioDocument: every keystroke edits the
// document (one merged undo step per field), and the derived numbers beside the inputs come from the
// document's Solution. The editor computes no physics; it only converts what a person types into a Scenario.
#include <ascent/model/scenario.hpp>
#include <ascent/model/solution.hpp>

#include <QHash>
#include <QPointer>
#include <QString>
#include <QWidget>

#include <array>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QGridLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QScrollArea;
class QTableWidget;

namespace ascent::ui {

class ScenarioDocument;

class ScenarioEditor : public QWidget {
    Q_OBJECT
public:
    /// How a stage's mass is entered; the scenario keys each form uses.
    enum class MassForm { EmptyAndPropellant, StageMassAndRatio, StageMassAndPropellant };
    /// How a stage's propulsion is entered: I_sp in m/s, I_sp in s (the unit toggle), or thrust.
    /// How a stage's propulsion is given: at sea level (with a nozzle exit area; the figure whatever the
    /// air without one), or in vacuum.
    enum class Propulsion {
        IspMetresPerSecond,
        IspSeconds,
        Thrust,
        VacuumIspMetresPerSecond,
        VacuumIspSeconds,
        VacuumThrust
    };

    explicit ScenarioEditor(ScenarioDocument* document, QWidget* parent = nullptr);
    ~ScenarioEditor() override;

    ScenarioDocument* document() const { return m_document; }

    /// λ, ε and I_sp only, one stage (Fig. 4-11).
    bool isDimensionless() const { return m_dimensionless; }

    /// The widget that edits a field path of the scenario ("payload_mass", "stages[1].isp"), or the closest
    /// control for a key the current form does not show; nullptr where there is none.
    QWidget* fieldWidget(const QString& field) const;
    /// fieldWidget() where it is a line edit.
    QLineEdit* fieldEdit(const QString& field) const;
    /// Whether the widget is marked as holding an invalid value.
    static bool isMarkedInvalid(const QWidget* widget);
    /// The messages shown under the form, one per line.
    QString messageText() const;
    /// The fields whose text is not a number, each as its message says it ("… is not a number"): the
    /// document keeps their last values, which a save writes.
    QStringList unparsedFields() const;
    /// Moves the focus to the field of that path (and scrolls it into sight): a click on its problem.
    void focusField(const QString& field);
    /// The list of current problems under the form (rich text: each problem links to its field).
    QLabel* messagesLabel() const { return m_messages; }
    QTableWidget* stageTable() const { return m_stageTable; }
    QTableWidget* derivedTable() const { return m_derivedTable; }
    QComboBox* massFormBox(int stage) const;
    QComboBox* propulsionBox(int stage) const;
    QCheckBox* dimensionlessBox() const { return m_dimensionlessBox; }
    QComboBox* atmosphereBox() const { return m_atmosphere; }
    QCheckBox* pitchOverBox() const { return m_pitchOverBox; }
    /// Drag coefficient, reference area and nozzle exit area of each stage, one row per stage.
    QTableWidget* airTable() const { return m_airTable; }
    /// The lift keys of each stage (k, C_L*, C_L^α, A, B), one row per stage.
    QTableWidget* liftTable() const { return m_liftTable; }
    /// The scenario keys of the lift table's columns, in order.
    static const std::array<const char*, 5>& liftKeys();

public Q_SLOTS:
    void setDimensionless(bool on);
    void addStage();
    /// Removes the selected stage (the last where none is selected).
    void removeStage();
    void moveStageUp();
    void moveStageDown();
    /// Sets every text of the editor in the current language and number format.
    void retranslateUi();

    /// As wide as the form needs, so that it scrolls up and down but never sideways: the window's minimum
    /// width follows from it.
    QSize minimumSizeHint() const override;

Q_SIGNALS:
    /// The first message about the input, for the status bar; empty when all is valid.
    void statusMessage(const QString& message);
    void dimensionlessChanged(bool on);

protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct StageRow {
        QComboBox* massForm = nullptr;
        QLineEdit* firstMass = nullptr;
        QLineEdit* secondMass = nullptr;
        QComboBox* propulsion = nullptr;
        QLineEdit* propulsionValue = nullptr;
        QLineEdit* massFlow = nullptr;
        QLineEdit* dragCoefficient = nullptr; ///< read-only where the stage has a C_D(M) table
        QLineEdit* referenceArea = nullptr;
        QLineEdit* nozzleExitArea = nullptr;
        QLineEdit* coastBefore = nullptr; ///< disabled on the first stage
        std::array<QLineEdit*, 5> lift{}; ///< the edits of liftKeys(), in order
        MassForm form = MassForm::EmptyAndPropellant;
        Propulsion propulsionKind = Propulsion::IspMetresPerSecond;
        int shownForm = -1;          ///< the form the cells' words describe
        int shownPropulsion = -1;    ///< the propulsion the value cell's words describe
        bool shownDragTable = false; ///< the drag cell says "table", not a number
    };
    enum class Slot {
        FirstMass,
        SecondMass,
        PropulsionValue,
        MassFlow,
        DragCoefficient,
        ReferenceArea,
        NozzleExitArea,
        CoastBefore,
        Lift ///< the first of liftKeys(); Lift + i is the i-th
    };

    void buildUi();
    QLineEdit* makeNumberEdit(QWidget* parent, int digits = 10);
    void connectTopField(QLineEdit* edit, const QString& field);
    void ensureRowCount(int count);
    void createRow(int row);
    void updateRow(int row, bool force);
    void updateTabOrder();
    void placeStageButtons();
    void refresh(bool force = false);
    /// The launch mass field: typed where it defines the scenario, else the derived m_0, read-only.
    void updateLaunchMass(bool force);
    static bool launchMassDefinesScenario(const model::Scenario& s);
    void updateDerived();
    void updateMessages();
    void setFieldText(QLineEdit* edit, const std::optional<double>& value, bool force, int significant = 0);

    void topFieldEdited(QLineEdit* edit, const QString& field, const QString& text);
    void stageFieldEdited(int row, Slot slot, const QString& text);
    void dimensionlessFieldEdited(const QString& field, const QString& text);
    void massFormChosen(int row, int index);
    void propulsionChosen(int row, int index);
    void gravityChosen(int index);
    void roundEarthToggled(bool on);
    void atmosphereChosen(int index);
    void pitchOverToggled(bool on);
    void selectStage(int row);
    int selectedStage() const;

    QString stageKey(int row, Slot slot) const;
    QString tooltipForKey(const QString& key) const;
    QString accessibleNameForKey(const QString& key, int stage) const;
    QString headerForKey(const QString& key) const;
    bool fitsDimensionless(const model::Scenario& scenario) const;
    void setParseError(QWidget* widget, const QString& field, bool bad);
    void markInvalid(QWidget* widget, const QString& message);

    ScenarioDocument* m_document;
    bool m_updating = false;
    bool m_dimensionless = false;
    /// The scenario before the dimensionless mode replaced it (one stage of λ, ε and I_sp), which switching
    /// the mode off brings back; and the one the switch set, with the undo index after it: where nothing
    /// was edited since, switching off undoes the switch instead (no undo step is left behind).
    std::optional<model::Scenario> m_beforeDimensionless;
    std::optional<model::Scenario> m_enteredDimensionless;
    int m_undoIndexAfterEntry = -1;

    QGroupBox* m_vehicleGroup = nullptr;
    QLabel* m_titleLabel = nullptr;
    QLineEdit* m_title = nullptr;
    QLabel* m_payloadLabel = nullptr;
    QLineEdit* m_payload = nullptr;
    QLabel* m_launchLabel = nullptr;
    QLineEdit* m_launch = nullptr;
    QLabel* m_gravityLabel = nullptr;
    QComboBox* m_gravity = nullptr;
    QLabel* m_g0Label = nullptr;
    QLineEdit* m_g0 = nullptr;
    QLabel* m_radiusLabel = nullptr;
    QLineEdit* m_radius = nullptr;
    QCheckBox* m_roundEarth = nullptr; ///< "earth_curvature"
    QLabel* m_latitudeLabel = nullptr;
    QLineEdit* m_latitude = nullptr; ///< "launch_site.latitude_deg"
    QLabel* m_azimuthLabel = nullptr;
    QLineEdit* m_azimuth = nullptr; ///< "launch_site.azimuth_deg"

    QGroupBox* m_airGroup = nullptr;
    QLabel* m_atmosphereLabel = nullptr;
    QComboBox* m_atmosphere = nullptr;
    QLabel* m_airNote = nullptr;
    QCheckBox* m_pitchOverBox = nullptr;
    QLabel* m_pitchTimeLabel = nullptr;
    QLineEdit* m_pitchTime = nullptr;
    QLabel* m_pitchAngleLabel = nullptr;
    QLineEdit* m_pitchAngle = nullptr;
    QLabel* m_pitchDurationLabel = nullptr;
    QLineEdit* m_pitchDuration = nullptr; ///< "pitch_over.duration", optional
    QLabel* m_angleOfAttackLabel = nullptr;
    QLineEdit* m_angleOfAttack = nullptr;
    QLabel* m_airTableLabel = nullptr;
    QTableWidget* m_airTable = nullptr;
    QLabel* m_liftTableLabel = nullptr;
    QTableWidget* m_liftTable = nullptr;
    /// What the gravity turn starts from when it is switched on: the last one shown, with its α.
    model::PitchOver m_lastPitchOver{10.0, 85.0, std::nullopt};
    std::optional<double> m_lastAngleOfAttack;

    QCheckBox* m_dimensionlessBox = nullptr;
    QGroupBox* m_dimensionlessGroup = nullptr;
    QLabel* m_lambdaLabel = nullptr;
    QLineEdit* m_lambda = nullptr;
    QLabel* m_epsilonLabel = nullptr;
    QLineEdit* m_epsilon = nullptr;
    QLabel* m_ispLabel = nullptr;
    QLineEdit* m_isp = nullptr;

    QGroupBox* m_stageGroup = nullptr;
    QTableWidget* m_stageTable = nullptr;
    std::vector<StageRow> m_rows;
    QPushButton* m_add = nullptr;
    QPushButton* m_remove = nullptr;
    QPushButton* m_up = nullptr;
    QPushButton* m_down = nullptr;
    QGridLayout* m_stageButtons = nullptr;
    bool m_buttonsInTwoRows = false;
    QScrollArea* m_scroll = nullptr;

    QGroupBox* m_derivedGroup = nullptr;
    QLabel* m_staleLabel = nullptr;
    QTableWidget* m_derivedTable = nullptr;
    std::vector<double> m_derivedWidths; ///< the widest number of each column when it was sized
    int m_stageRowsFitted = -1;          ///< the stage tables' rows when their heights were fitted
    QLabel* m_messages = nullptr;
    QString m_messagesPlain; ///< the messages as plain text, one a line

    QHash<QWidget*, QString> m_parseErrors; ///< the widget's text is not a number: field path
    /// The message of a field in m_parseErrors: its name and what it shows.
    static QString notANumber(const QWidget* widget, const QString& field);
    /// While another field's edit is shown: a field whose text is not a number keeps that text (the
    /// person's typing, still to be corrected) instead of the document's last value. An undo, a redo or an
    /// open replaces it.
    bool m_keepUnparsed = false;
    std::vector<QPointer<QWidget>> m_marked;
    QHash<QWidget*, QString> m_baseToolTips;
};

} // namespace ascent::ui
