#pragma once
// The operators' observations page (issue: "Observations"): find a source in the catalogue or
// give it by coordinates, see its visibility over the night, choose a mode and its parameters,
// preview the feed's path in the 3D view, add it to the queue; and the queue itself
// (QueueView). The GUI computes nothing on its own thread: the visibility and the preview are
// made by an ObservationsWorker on the page's thread and come back as queued signals; the
// queue is edited only through MachineClient, whose replies carry the core's reasons.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QThread>
#include <QTreeWidget>
#include <QWidget>
#include <optional>
#include <vector>

#include "core/observations/Observation.hpp"
#include "core/sky/Catalogue.hpp"
#include "ui/console/MachineClient.hpp"
#include "ui/observations/ObservationsWorker.hpp"
#include "ui/observations/QueueView.hpp"
#include "ui/observations/VisibilityPlot.hpp"

namespace m3::ui {

class ObservationsPage : public QWidget {
    Q_OBJECT
  public:
    /// How the start of a new observation is given.
    enum class StartKind { NowPlusMargin, AtUtc, WhenVisible };

    /// The client and the catalogue (e.g. sky::defaultCataloguePath() loaded) are used as
    /// they are; the client must outlive the page.
    ObservationsPage(MachineClient& client, const sky::Catalogue& catalogue,
                     QWidget* parent = nullptr);
    ~ObservationsPage() override;

    QueueView* queueView() const { return queue_; }
    VisibilityPlot* visibilityPlot() const { return plot_; }
    /// The source selected in the list (nullopt: none).
    std::optional<sky::SourceCoordinates> selectedSource() const;
    /// Selects the first visible list entry of that name (as the catalogue matches names);
    /// false when there is none.
    bool selectSource(const QString& name);
    /// The observation the form describes for the selected source, or nullopt with the reason.
    std::optional<obs::Observation> observationFromForm(QString* error = nullptr) const;
    /// The present: the snapshot's simulated UTC, the system clock before the first one.
    double nowUnixS() const;
    /// The texts shown after an add, a preview and a coordinate entry.
    QString addStatusText() const { return addStatus_->text(); }
    QString previewStatusText() const { return previewStatus_->text(); }
    QString coordinateErrorText() const { return coordError_->text(); }

  public slots:
    void setFilter(const QString& text);
    /// The coordinate form's source into the list, selected (or its reason shown).
    bool addSourceByCoordinates();
    void addToQueue();
    void previewSelected();

  signals:
    /// The feed's positions along the previewed observation (global frame, metres), for the
    /// 3D view's path.
    void previewPath(const std::vector<m3::Vec3>& feedPointsM);
    /// An add was accepted: the new entry's id.
    void observationAdded(qint64 id);
    /// An add was refused: the core's reason.
    void addRefused(const QString& reason);
    /// A visibility curve has been shown for the selected source.
    void visibilityShown(const QString& sourceName);

    // To the worker (queued).
    void requestVisibility(quint64 request, const m3::sky::SourceCoordinates& source,
                           double nowUnixS);
    void requestPreview(quint64 request, const m3::obs::Observation& observation, double nowUnixS);

  private:
    struct SourceRow {
        sky::CatalogueEntry entry;
        bool byCoordinates = false;
    };
    QWidget* buildSources();
    QWidget* buildForm();
    void addSourceRow(const SourceRow& row);
    void onSourceSelected();
    void onVisibility(quint64 request, const VisibilityCurve& curve);
    void onPreview(quint64 request, const PathPreview& preview);
    void onReplied(quint64 id, const QString& what, const service::CommandReply& reply);
    void onSnapshot(const service::ServiceSnapshot& snapshot);
    void updateModeParams();
    void updateStartField();
    void setStatus(QLabel* label, const QString& text, bool error);

    MachineClient& client_;
    std::vector<SourceRow> sources_;
    QThread workerThread_;
    ObservationsWorker* worker_ = nullptr;
    quint64 visibilityRequest_ = 0;
    quint64 previewRequest_ = 0;
    QSet<quint64> pendingAdds_;

    QLineEdit* search_ = nullptr;
    QTreeWidget* list_ = nullptr;
    QLineEdit* coordName_ = nullptr;
    QLineEdit* coordRa_ = nullptr;
    QLineEdit* coordDec_ = nullptr;
    QPushButton* coordAdd_ = nullptr;
    QLabel* coordError_ = nullptr;
    VisibilityPlot* plot_ = nullptr;
    QLabel* visibilitySummary_ = nullptr;
    QComboBox* mode_ = nullptr;
    QComboBox* startKind_ = nullptr;
    QSpinBox* startMargin_ = nullptr;
    QLineEdit* startUtc_ = nullptr;
    QDoubleSpinBox* duration_ = nullptr;
    QStackedWidget* modeParams_ = nullptr;
    QDoubleSpinBox* offOffset_ = nullptr;
    QComboBox* offFrame_ = nullptr;
    QSpinBox* cycles_ = nullptr;
    QComboBox* mapFrame_ = nullptr;
    QDoubleSpinBox* mapWidth_ = nullptr;
    QDoubleSpinBox* mapHeight_ = nullptr;
    QDoubleSpinBox* rowSpacing_ = nullptr;
    QDoubleSpinBox* scanSpeed_ = nullptr;
    QPushButton* preview_ = nullptr;
    QPushButton* add_ = nullptr;
    QLabel* previewStatus_ = nullptr;
    QLabel* addStatus_ = nullptr;
    QueueView* queue_ = nullptr;
};

}  // namespace m3::ui
