#include "core/service/MachineLink.hpp"

namespace m3::service {

const char* toString(QueueAction action) {
    switch (action) {
        case QueueAction::Run:
            return "run";
        case QueueAction::Stop:
            return "stop";
        case QueueAction::Hold:
            return "hold";
        case QueueAction::Resume:
            return "resume";
        case QueueAction::Abort:
            return "abort";
        case QueueAction::Add:
            return "add";
        case QueueAction::Remove:
            return "remove";
        case QueueAction::MoveUp:
            return "move up";
        case QueueAction::MoveDown:
            return "move down";
    }
    return "?";
}

}  // namespace m3::service
