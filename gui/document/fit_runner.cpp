#include "document/fit_runner.h"

#include "nullspace_studio/error.h"

#include <QCoreApplication>

#include <QtConcurrent>
#include <QTimerEvent>

namespace nss::gui {

QString noDemonstrationsMessage(const NoDemonstrationsError& e)
{
    return QCoreApplication::translate("FitRunner",
                                       "No demonstrations were found (%1). Mark them on the timeline (right-click, Add "
                                       "Demonstration Here, then drag its edges) or type their frames in the "
                                       "Demonstrations panel.")
        .arg(QString::fromStdString(e.seen()));
}

FitRunner::FitRunner(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<std::shared_ptr<const nss::FitOutcome>>();
    qRegisterMetaType<nss::FitRequest>();
    connect(&mWatcher, &QFutureWatcher<Result>::finished, this, &FitRunner::onFinished);
}

FitRunner::~FitRunner()
{
    cancel();
    wait();
}

void FitRunner::start(std::vector<std::shared_ptr<const Recording>> takes, FitRequest request,
                      std::shared_ptr<const ObjectLibrary> objects)
{
    cancel();
    wait();
    mCancel = std::make_shared<std::atomic<bool>>(false);
    mPercent = std::make_shared<std::atomic<int>>(0);
    mObjects = objects;
    request.objects = objects.get();
    auto cancelFlag = mCancel;
    auto percent = mPercent;
    request.selection.progress = [cancelFlag, percent](double done) {
        percent->store(int(100 * done));
        return !cancelFlag->load();
    };
    request.selection.keepGoing = [cancelFlag] { return !cancelFlag->load(); };  // Cancel while detecting, too
    mRequest = request;
    mWatcher.setFuture(QtConcurrent::run([takes, request, objects]() {
        Result r;
        std::vector<const Recording*> raw;
        for (const auto& t : takes) raw.push_back(t.get());
        try {
            r.outcome = std::make_shared<const FitOutcome>(runFit(raw, request));
        } catch (const Cancelled&) {
            r.cancelled = true;
        } catch (const NoDemonstrationsError& e) {
            r.error = noDemonstrationsMessage(e);
        } catch (const InputError& e) {
            r.error = QString::fromStdString(e.message());
        } catch (const std::exception& e) {
            r.error = QString::fromStdString(e.what());
        }
        return r;
    }));
    emit progress(0);
    mTimer = startTimer(50);
}

void FitRunner::cancel()
{
    if (mCancel) mCancel->store(true);
}

bool FitRunner::isRunning() const { return mWatcher.isRunning(); }

void FitRunner::wait() { mWatcher.waitForFinished(); }

void FitRunner::timerEvent(QTimerEvent*)
{
    if (mPercent) emit progress(mPercent->load());
}

void FitRunner::onFinished()
{
    if (mTimer) killTimer(mTimer);
    mTimer = 0;
    Result r = mWatcher.result();
    FitRequest req = mRequest;
    req.selection.progress = nullptr;
    req.selection.keepGoing = nullptr;
    if (r.cancelled || (mCancel && mCancel->load())) emit cancelled();
    else if (!r.error.isEmpty()) emit failed(r.error);
    else emit finished(r.outcome, req);
}

} // namespace nss::gui
