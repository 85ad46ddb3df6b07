#pragma once
// Runs a fit off the GUI thread (a fit of 10^6 poses takes about a second) with progress and Cancel.
// One job at a time: starting a new one cancels the running one, whose result is dropped.
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/io/recording.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <memory>

namespace nss::gui {

// "Found no demonstrations" in the editor's words: what the take showed, and how to mark them here.
QString noDemonstrationsMessage(const NoDemonstrationsError& e);

class FitRunner : public QObject
{
    Q_OBJECT
public:
    explicit FitRunner(QObject* parent = nullptr);
    ~FitRunner() override;

    // The recordings are shared so the document may drop a take while the job still reads it.
    void start(std::vector<std::shared_ptr<const Recording>> takes, FitRequest request,
               std::shared_ptr<const ObjectLibrary> objects);
    void cancel();
    bool isRunning() const;
    // Blocks until the running job ends (tests, and closing the window).
    void wait();

signals:
    void progress(int percent);
    void finished(std::shared_ptr<const nss::FitOutcome> outcome, nss::FitRequest request);
    void failed(const QString& message);
    void cancelled();

private:
    struct Result
    {
        std::shared_ptr<const FitOutcome> outcome;
        QString error;
        bool cancelled = false;
    };
    QFutureWatcher<Result> mWatcher;
    std::shared_ptr<std::atomic<bool>> mCancel;
    std::shared_ptr<std::atomic<int>> mPercent;
    FitRequest mRequest;
    std::shared_ptr<const ObjectLibrary> mObjects;
    int mTimer = 0;
    void timerEvent(QTimerEvent*) override;
    void onFinished();
};

} // namespace nss::gui

Q_DECLARE_METATYPE(std::shared_ptr<const nss::FitOutcome>)
Q_DECLARE_METATYPE(nss::FitRequest)
