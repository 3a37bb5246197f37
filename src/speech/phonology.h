// From timed phonemes to prosodic structure: lexical stress (aligned from espeak-ng's phoneme
// transcription), syllables, pitch accents and the nucleus of the intonation phrase.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "speech/phrase.h"

namespace coverbal::speech {

// espeak-ng's transcription of what it spoke (its phoneme mnemonics run together, words separated by
// spaces, ' before a primary and , before a secondary stressed vowel: "and n'aU t'eIk D@ b'A@") is walked
// in step with the phonemes of its events, which carry no stress, and each syllabic phoneme takes the
// stress written before it. Returns how many syllabic phonemes could not be found in the transcription.
int align_stress(std::string_view transcription, std::span<Phoneme> phonemes);

// One syllable per syllabic phoneme of each word. Consonants between two vowels of a word: the last one
// opens the later syllable, the others close the earlier one; a word's first and last consonants go to its
// first and last syllables.
std::vector<Syllable> syllabify(std::span<const Phoneme> phonemes);

// The pitch accents (syllables with primary stress) and the nucleus: with narrow focus the strongest
// syllable of the focus word (made an accent if espeak-ng did not stress it), otherwise the last accent
// (the nuclear accent of broad focus). Sets phrase.accents and phrase.nucleus from phrase.syllables.
void find_accents(Phrase& phrase, std::optional<int> focus);

}  // namespace coverbal::speech
