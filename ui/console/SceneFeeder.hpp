#pragma once
// Builds the 3D view's SceneState from the machine's snapshots off the GUI thread (it solves
// six catenaries and the platform's forward kinematics), at most one build in flight: a frame
// that arrives while one is built is skipped, never queued, so a slow build never lags the view.
#include <QObject>
#include <QThread>
#include <atomic>
#include <memory>
#include <optional>

#include "core/service/MachineLink.hpp"
#include "ui/scene/SceneBuilder.hpp"
#include "ui/scene/SceneState.hpp"

namespace m3::ui {

class SceneBuildWorker : public QObject {
    Q_OBJECT
  public:
    SceneBuildWorker(const Config& config, std::optional<service::PlantDrawing> plant);
  public slots:
    void build(const m3::service::ServiceSnapshot& snapshot, const m3::ui::Polyline& ahead);
  signals:
    void built(const m3::ui::SceneState& state);

  public:
    std::atomic<bool> busy{false};

  private:
    SceneBuilder builder_;
    std::optional<TruthInput> truth_;
    Polyline travelled_;
};

class SceneFeeder : public QObject {
    Q_OBJECT
  public:
    SceneFeeder(const Config& config, std::optional<service::PlantDrawing> plant,
                QObject* parent = nullptr);
    ~SceneFeeder() override;
    /// Asks for a build from this snapshot unless one is in flight.
    void offer(const service::ServiceSnapshot& snapshot);
    /// The path drawn ahead of the feed (an observation's preview or the loaded path).
    void setPathAhead(const Polyline& pointsM) { ahead_ = pointsM; }

  signals:
    void sceneReady(const m3::ui::SceneState& state);
    void buildRequested(const m3::service::ServiceSnapshot& snapshot,
                        const m3::ui::Polyline& ahead);

  private:
    QThread thread_;
    SceneBuildWorker* worker_ = nullptr;
    Polyline ahead_;
};

}  // namespace m3::ui

Q_DECLARE_METATYPE(m3::ui::SceneState)
Q_DECLARE_METATYPE(m3::ui::Polyline)
