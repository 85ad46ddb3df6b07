#pragma once
// The generic undoable change of one document value (Tiled's ChangeValue): it remembers the old value,
// sets the new one through a setter, and successive changes with the same merge key (a slider or
// handle drag) merge into one undo step.
#include <QUndoCommand>

#include <functional>

namespace nss::gui {

template <class Value>
class ChangeValueCommand : public QUndoCommand
{
public:
    using Setter = std::function<void(const Value&)>;
    // mergeId < 0: never merges. mergeKey tells apart values of the same kind (constraint 1 vs 2).
    ChangeValueCommand(const QString& text, Value oldValue, Value newValue, Setter set, int mergeId = -1,
                       long mergeKey = 0, QUndoCommand* parent = nullptr)
        : QUndoCommand(text, parent), mOld(std::move(oldValue)), mNew(std::move(newValue)), mSet(std::move(set)),
          mId(mergeId), mKey(mergeKey)
    {
    }
    void redo() override
    {
        QUndoCommand::redo();
        mSet(mNew);
    }
    void undo() override
    {
        mSet(mOld);
        QUndoCommand::undo();
    }
    int id() const override { return mId; }
    bool mergeWith(const QUndoCommand* other) override
    {
        auto* o = dynamic_cast<const ChangeValueCommand*>(other);
        if (!o || o->mId != mId || o->mKey != mKey || mId < 0 || childCount() || o->childCount()) return false;
        mNew = o->mNew;
        return true;
    }

private:
    Value mOld, mNew;
    Setter mSet;
    int mId;
    long mKey;
};

} // namespace nss::gui
