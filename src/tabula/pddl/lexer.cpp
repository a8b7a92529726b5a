#include "tabula/pddl/lexer.hpp"

#include "tabula/common/text.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "tabula/pddl/parser.hpp"

namespace tabula::pddl::detail {
namespace {

constexpr bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
constexpr bool is_digit(char c) { return c >= '0' && c <= '9'; }
constexpr bool is_name_char(char c) { return is_letter(c) || is_digit(c) || c == '-' || c == '_'; }

/// Characters that may be part of a word (name, variable, keyword, number or symbol); which
/// arrangements are valid is decided once the whole word is read.
constexpr bool is_word_char_slow(char c) {
  switch (c) {
    case '?':
    case ':':
    case '.':
    case '=':
    case '<':
    case '>':
    case '+':
    case '*':
    case '/': return true;
    default: return is_name_char(c);
  }
}

/// What each byte is, as bits of one table lookup (the reader's inner loops test these).
enum CharClass : unsigned char {
  kSpace = 1U << 0U,         ///< blank: space, tab, newline, return, form feed, vertical tab
  kWord = 1U << 1U,          ///< may be part of a word
  kWordContinue = 1U << 2U,  ///< may continue a word: a word character but '?'
  kNameChar = 1U << 3U,      ///< letter, digit, '-', '_'
  kUpper = 1U << 4U,         ///< 'A'..'Z'
};

constexpr std::array<unsigned char, 256> make_classes() {
  std::array<unsigned char, 256> classes{};
  for (int b = 0; b < 256; ++b) {
    const char c = static_cast<char>(b);
    unsigned char bits = 0;
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') bits |= kSpace;
    if (is_word_char_slow(c)) bits |= kWord;
    if (is_word_char_slow(c) && c != '?') bits |= kWordContinue;
    if (is_name_char(c)) bits |= kNameChar;
    if (c >= 'A' && c <= 'Z') bits |= kUpper;
    classes[static_cast<std::size_t>(b)] = bits;
  }
  return classes;
}
constexpr std::array<unsigned char, 256> kClasses = make_classes();

unsigned char char_class(char c) { return kClasses[static_cast<unsigned char>(c)]; }

char to_lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool is_plain_name(std::string_view word) {
  if (word.empty() || !is_letter(word[0])) return false;
  for (char c : word) {
    if (!is_name_char(c)) return false;
  }
  return true;
}

bool is_number(std::string_view word) {
  std::size_t i = 0;
  if (i < word.size() && word[i] == '-') ++i;
  const std::size_t integer_start = i;
  while (i < word.size() && is_digit(word[i])) ++i;
  if (i == integer_start) return false;
  if (i == word.size()) return true;
  if (word[i] != '.') return false;
  ++i;
  const std::size_t fraction_start = i;
  while (i < word.size() && is_digit(word[i])) ++i;
  return i > fraction_start && i == word.size();
}

bool is_symbol(std::string_view word) {
  static constexpr std::array<std::string_view, 9> kSymbols = {
      "=", "<", ">", "<=", ">=", "+", "-", "*", "/"};
  for (std::string_view s : kSymbols) {
    if (word == s) return true;
  }
  return false;
}

std::string describe_char(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= ' ' && byte < 0x7f) return std::string("'") + c + "'";
  std::array<char, 8> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "0x%02x", static_cast<unsigned>(byte));
  return buffer.data();
}

/// Nodes are kept in blocks that never move, so that a list's items can point at them; a block
/// holds at first this many nodes, each next one twice as many up to kMaxBlockNodes.
constexpr std::size_t kFirstBlockNodes = 64;
/// Largest block (64 KB of nodes): big enough that allocation costs nothing per node, small
/// enough to stay below malloc's mmap threshold (128 KB), so that the memory of one parse is
/// reused by the next rather than mapped and faulted in afresh.
constexpr std::size_t kMaxBlockNodes = std::size_t{1} << 10U;

/// A node while its list is open: a Node (trivially copyable; the reader moves every node once,
/// from its stack into a block).
using PendingNode = Node;
static_assert(std::is_trivially_copyable_v<Node>, "nodes are copied as bytes into the blocks");

/// What the root owns: the lower-cased copies of the words that have upper-case letters, and
/// the blocks of nodes. The nodes in the blocks are never destroyed one by one: their storage
/// have no handles (only the root Document holds one), so their destructors would do nothing.
struct Storage {
  struct Block {
    Node* nodes = nullptr;
    std::size_t capacity = 0;
    std::size_t size = 0;
    /// How many items of the root (or the root itself) have nodes here and were not released:
    /// the block is freed when none is left.
    std::size_t users = 0;
  };
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  /// The blocks that hold nodes below one item of the root: maybe the block that was current
  /// when the item began (`shared`), and the blocks [first, last) added while it was read (each
  /// for its nodes).
  struct BlockRange {
    std::size_t shared = kNone;
    std::size_t first = 0;
    std::size_t last = 0;
  };
  std::unique_ptr<char[]> words;
  std::vector<Block> blocks;
  std::vector<BlockRange> items;  ///< per item of the root (empty for a word)

  Storage() = default;
  Storage(const Storage&) = delete;
  Storage& operator=(const Storage&) = delete;
  ~Storage() {
    for (const Block& block : blocks) ::operator delete(block.nodes);
  }

  /// Frees the blocks below item `item` of the root that no other unreleased item uses.
  void release(std::size_t item) {
    const BlockRange range = items[item];
    items[item] = BlockRange{};
    if (range.shared != kNone) unuse(range.shared);
    for (std::size_t b = range.first; b < range.last; ++b) unuse(b);
  }

  void unuse(std::size_t b) {
    if (--blocks[b].users > 0) return;  // another item (or the root) still has nodes there
    ::operator delete(blocks[b].nodes);
    blocks[b] = Block{};
  }

  /// Item `item` of the root stores nodes in block `b`.
  void use(std::size_t item, std::size_t b) {
    BlockRange& range = items[item];
    if (b < range.first) {  // the block that was current when the item began
      if (range.shared == kNone) {
        range.shared = b;
        ++blocks[b].users;
      }
    } else if (b >= range.last) {  // blocks are added in order: its first nodes there
      range.last = b + 1;
      ++blocks[b].users;
    }
  }

  /// A new last block with room for `capacity` nodes; returns its index.
  std::size_t add_block(std::size_t capacity) {
    blocks.reserve(blocks.size() + 1);  // so that the push below cannot fail and leak
    Block block;
    block.nodes = static_cast<Node*>(::operator new(capacity * sizeof(Node)));
    block.capacity = capacity;
    blocks.push_back(block);
    return blocks.size() - 1;
  }
};

class Reader {
 public:
  Reader(std::string_view text, const std::string& file, const ParseOptions& options)
      : text_(text), file_(file), options_(options), storage_(std::make_shared<Storage>()) {
    bytes_ = text.size();
  }

  Document read() {
    // An explicit stack instead of recursion: the depth is bounded anyway, but this keeps the
    // reader's own stack use constant. `pending` holds the open lists and the items read so far
    // for each; `open` the index in `pending` of each open list.
    //
    // The position (pos, line, line_start) lives in locals, which the compiler keeps in
    // registers across the stores into the stacks; the members are set from them only where a
    // function reads them (an error, a word, the end).
    PendingNode document;
    const std::size_t size = text_.size();
    const char* const data = text_.data();
    std::size_t pos = 0;
    int line = 1;
    std::size_t line_start = 0;
    int tokens_left = kLimitCheckInterval;  // tokens before the next look at the limits
    const auto sync = [&] {
      pos_ = pos;
      line_ = line;
      line_start_ = line_start;
    };
    const auto column = [&](std::size_t at) {
      return static_cast<int>(std::min<std::size_t>(at - line_start + 1, INT_MAX));
    };
    for (;;) {
      // Blanks and comments.
      while (pos < size) {
        const char c = data[pos];
        const unsigned char bits = char_class(c);
        if ((bits & kSpace) != 0) {
          if (c == '\n') {
            if (line < INT_MAX) ++line;
            line_start = pos + 1;
          }
          ++pos;
        } else if (c == ';') {
          const void* newline = std::memchr(data + pos, '\n', size - pos);
          pos = newline == nullptr
                    ? size
                    : static_cast<std::size_t>(static_cast<const char*>(newline) - data);
        } else {
          break;
        }
      }
      if (pos >= size) break;
      const char c = data[pos];
      if (--tokens_left == 0) {
        tokens_left = kLimitCheckInterval;
        check_limits();
      }
      if (c == '(') {
        if (static_cast<int>(open_.size()) >= kMaxNestingDepth) {
          sync();
          fail(pos, "nesting too deep");
        }
        if (open_.empty() && document.is_list) {
          sync();
          fail(pos, "unexpected text after the definition");
        }
        PendingNode list;
        list.is_list = true;
        list.line = line;
        list.column = column(pos);
        open_.push_back(pending_.size());
        pending_.push_back(list);
        if (open_.size() == 2) begin_item();
        ++pos;
      } else if (c == ')') {
        if (open_.empty()) {
          sync();
          fail(pos, document.is_list ? "unexpected text after the definition" : "unexpected ')'");
        }
        ++pos;
        const std::size_t list = open_.back();
        open_.pop_back();
        pending_[list].items = store_items(list + 1);
        if (open_.empty()) {
          document = pending_[list];
          pending_.pop_back();
        }
      } else if ((char_class(c) & kWord) != 0) {
        sync();
        if (open_.empty() && document.is_list) fail(pos, "unexpected text after the definition");
        const std::size_t start = pos;
        const PendingNode word = read_word();
        pos = pos_;
        if (open_.empty()) fail(start, "expected '(', got " + quote(word.text));
        pending_.push_back(word);
        if (open_.size() == 1) begin_item();  // a word: no nodes below
      } else {
        sync();
        fail(pos, (open_.empty() && document.is_list) ? "unexpected text after the definition"
                                                      : "unexpected character " + describe_char(c));
      }
    }
    sync();
    if (!open_.empty()) {
      const PendingNode& innermost = pending_[open_.back()];
      throw_error(innermost.line, innermost.column, "unclosed '('");
    }
    if (!document.is_list) fail(size, "expected a definition, got end of file");
    Document root;
    static_cast<Node&>(root) = document;
    root.storage = std::move(storage_);
    return root;
  }

 private:
  int column_of(std::size_t pos) const {
    return static_cast<int>(std::min<std::size_t>(pos - line_start_ + 1, INT_MAX));
  }
  void set_position(PendingNode& node, std::size_t pos) const {
    node.line = line_;
    node.column = column_of(pos);
  }

  /// An item of the root begins: the blocks added from now on are its own (until the next).
  void begin_item() {
    Storage::BlockRange range;
    range.first = range.last = storage_->blocks.size();
    storage_->items.push_back(range);
  }

  /// Moves pending_[first..] into the current block (a new one when they do not fit) and returns
  /// the view of them there. Records which blocks hold the nodes below each item of the root, so
  /// that release_items can free them.
  NodeList store_items(std::size_t first) {
    const std::size_t count = pending_.size() - first;
    if (count == 0) return {};
    Storage& storage = *storage_;
    std::size_t index = 0;
    if (open_.empty() || count > next_block_nodes_ / 2) {
      // The root's own items, or a long list (a big :init): a block of its own; the current one
      // stays current for the short lists that follow.
      index = storage.add_block(count);
      bytes_ += count * sizeof(Node);
    } else {
      if (current_block_ == kNoBlock ||
          storage.blocks[current_block_].capacity - storage.blocks[current_block_].size < count) {
        current_block_ = storage.add_block(next_block_nodes_);
        bytes_ += next_block_nodes_ * sizeof(Node);
        next_block_nodes_ = std::min(next_block_nodes_ * 2, kMaxBlockNodes);
      }
      index = current_block_;
    }
    Storage::Block* const block = &storage.blocks[index];
    if (open_.empty()) {
      ++block->users;  // the root's own items: never released
    } else {
      storage.use(storage.items.size() - 1, index);
    }
    Node* const items = block->nodes + block->size;
    for (std::size_t i = 0; i < count; ++i) {
      ::new (static_cast<void*>(items + i)) Node(pending_[first + i]);
    }
    block->size += count;
    pending_.resize(first);
    return {items, count};
  }

  PendingNode read_word() {
    PendingNode node;
    set_position(node, pos_);
    const std::size_t size = text_.size();
    const char* const data = text_.data();
    const std::size_t start = pos_;
    // A '?' inside a word starts the next one: "(aircraft?a)" is "aircraft" and "?a", as Fast
    // Downward reads it (IPC's zenotravel writes it so); no name can hold a '?'.
    unsigned char all = char_class(data[start]);  // the bits every character has
    unsigned char any = all;                      // the bits some character has
    std::size_t end = start + 1;
    for (; end < size; ++end) {
      const unsigned char bits = char_class(data[end]);
      if ((bits & kWordContinue) == 0) break;
      all = static_cast<unsigned char>(all & bits);
      any = static_cast<unsigned char>(any | bits);
    }
    pos_ = end;
    std::string_view view(data + start, end - start);
    if ((any & kUpper) != 0) view = lower_case_copy(view);
    node.text = view;
    if ((all & kNameChar) != 0 && is_letter(view[0])) {
      node.kind = AtomKind::Name;  // the common case, decided without looking again
    } else if (is_number(view)) {
      node.kind = AtomKind::Number;
    } else if (is_symbol(view)) {
      node.kind = AtomKind::Symbol;
    } else if (view[0] == '?' && is_plain_name(view.substr(1))) {
      node.kind = AtomKind::Variable;
    } else if (view[0] == ':' && is_plain_name(view.substr(1))) {
      node.kind = AtomKind::Keyword;
    } else {
      fail(start, std::string(is_digit(view[0]) ? "invalid number " : "invalid name ") +
                      quote(view));
    }
    return node;
  }

  /// `word` lower-cased, in the storage's buffer of copies (made on the first such word; the
  /// copies are never longer than the text they come from).
  std::string_view lower_case_copy(std::string_view word) {
    if (words_ == nullptr) {
      storage_->words = std::make_unique_for_overwrite<char[]>(text_.size());
      words_ = storage_->words.get();
      bytes_ += text_.size();
    }
    char* const out = words_;
    for (std::size_t i = 0; i < word.size(); ++i) out[i] = to_lower(word[i]);
    words_ += word.size();
    return {out, word.size()};
  }

  /// The storage counted against the memory limit: the text, the copies of words, the blocks of
  /// nodes and the reader's stacks.
  std::uint64_t bytes_used() const {
    return bytes_ + pending_.capacity() * sizeof(PendingNode) +
           open_.capacity() * sizeof(std::size_t);
  }

  void check_limits() {
    if (bytes_used() > options_.memory_limit_bytes) {
      throw ParseLimitExceeded(ParseLimitExceeded::Limit::Memory, file_);
    }
    if (options_.deadline != std::chrono::steady_clock::time_point::max() &&
        std::chrono::steady_clock::now() > options_.deadline) {
      throw ParseLimitExceeded(ParseLimitExceeded::Limit::Time, file_);
    }
  }

  static std::string quote(std::string_view text) { return "'" + abbreviate(text) + "'"; }

  [[noreturn]] void fail(std::size_t pos, const std::string& message) const {
    throw_error(line_, column_of(pos), message);
  }

  [[noreturn]] void throw_error(int line, int column, const std::string& message) const {
    throw ParseError(SourceLocation{file_, line, column}, message);
  }

  std::string_view text_;
  const std::string& file_;
  const ParseOptions& options_;
  std::shared_ptr<Storage> storage_;
  char* words_ = nullptr;  ///< where the next lower-cased copy goes (null: no buffer yet)
  std::vector<PendingNode> pending_;
  std::vector<std::size_t> open_;
  std::size_t next_block_nodes_ = kFirstBlockNodes;
  /// The block that short lists go into (kNoBlock: none yet).
  static constexpr std::size_t kNoBlock = std::numeric_limits<std::size_t>::max();
  std::size_t current_block_ = kNoBlock;
  std::uint64_t bytes_ = 0;  ///< the text, the copies' buffer and the blocks' capacity
  std::size_t pos_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;  ///< where line_ starts in text_
};

}  // namespace

std::string abbreviate(std::string_view text) { return common::cut_token(text); }

void release_items(const Document& root, std::size_t index) {
  // The storage is the reader's, shared by the root and its copies; freeing blocks changes no
  // node that may still be read (the caller is done with everything below root.items[index]).
  auto* storage = static_cast<Storage*>(const_cast<void*>(root.storage.get()));
  if (storage != nullptr && index < storage->items.size()) storage->release(index);
}

Document read_document(std::string_view text, const std::string& file) {
  return read_document(text, file, ParseOptions{});
}

Document read_document(std::string_view text, const std::string& file,
                       const ParseOptions& options) {
  return Reader(text, file, options).read();
}

}  // namespace tabula::pddl::detail
